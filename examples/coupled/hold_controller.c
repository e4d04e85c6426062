/* The smallest user controller (docs/coupled.md "Bring your own controller"): it holds the
 * body at its reference pose and prints the lift-direction force every 10 steps. Build:
 *   cc -shared -fPIC -I. examples/coupled/hold_controller.c -o libhold_controller.so
 * and name it in a coupled-run file:  [controller]  library = "libhold_controller.so" */
#include <stdio.h>
#include <string.h>

#include "solver/coupling/vft_controller.h"

static int hold_create(const char* options, void** instance, char* error, int error_size) {
  (void)options;
  (void)error;
  (void)error_size;
  *instance = NULL;
  return 0;
}

static int hold_initial_pose(void* instance, vft_pose* pose, char* error, int error_size) {
  (void)instance;
  (void)error;
  (void)error_size;
  memset(pose, 0, sizeof *pose);
  pose->rotation[0] = pose->rotation[4] = pose->rotation[8] = 1.0;
  return 0;
}

static int hold_advance(void* instance, const vft_controller_input* in, vft_controller_output* out,
                        char* error, int error_size) {
  (void)error;
  (void)error_size;
  if (in->step % 10 == 0) printf("t %.4f s  force z %.3f N\n", in->time_s, in->total.force[2]);
  return hold_initial_pose(instance, &out->pose, error, error_size);
}

static void hold_destroy(void* instance) { (void)instance; }

static const vft_controller_api hold_api = {VFT_CONTROLLER_ABI_VERSION, "hold",       hold_create,
                                            hold_initial_pose,          hold_advance, hold_destroy};

const vft_controller_api* vft_controller_entry(void) { return &hold_api; }
