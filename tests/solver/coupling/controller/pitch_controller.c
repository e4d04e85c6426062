/* A user controller in C, built as a shared library by the test tree and loaded through
 * vft_controller.h: options "hold" keeps the body fixed; "pitch AMPLITUDE OMEGA" rotates it
 * about the mesh z axis (a 2-D mesh's pitch) by AMPLITUDE sin(OMEGA t) about the pivot
 * (0.25, 0, 0); "fail" fails in advance. Each step it reports one surface, "elevator", deflected
 * by the step number times 1e-3 rad, so the test sees outputs cross the ABI. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "solver/coupling/vft_controller.h"

typedef struct pitch_state {
  int mode; /* 0 hold, 1 pitch, 2 fail */
  double amplitude, omega;
  int calls;
  double last_force_x;
} pitch_state;

static void pitch_pose(const pitch_state* s, double t, vft_pose* p) {
  const double a = s->mode == 1 ? s->amplitude * sin(s->omega * t) : 0.0;
  const double rate = s->mode == 1 ? s->amplitude * s->omega * cos(s->omega * t) : 0.0;
  memset(p, 0, sizeof *p);
  p->rotation[0] = cos(a);
  p->rotation[1] = -sin(a);
  p->rotation[3] = sin(a);
  p->rotation[4] = cos(a);
  p->rotation[8] = 1.0;
  p->pivot[0] = 0.25;
  p->angular_velocity[2] = rate;
}

static int pitch_create(const char* options, void** instance, char* error, int error_size) {
  pitch_state* s = calloc(1, sizeof *s);
  if (!s) {
    snprintf(error, (size_t)error_size, "out of memory");
    return 1;
  }
  if (strncmp(options, "pitch", 5) == 0) {
    s->mode = 1;
    if (sscanf(options + 5, "%lf %lf", &s->amplitude, &s->omega) != 2) {
      snprintf(error, (size_t)error_size, "options: expected 'pitch AMPLITUDE OMEGA', got '%s'",
               options);
      free(s);
      return 1;
    }
  } else if (strcmp(options, "fail") == 0) {
    s->mode = 2;
  } else if (strcmp(options, "hold") != 0) {
    snprintf(error, (size_t)error_size, "unknown options '%s'", options);
    free(s);
    return 1;
  }
  *instance = s;
  return 0;
}

static int pitch_initial_pose(void* instance, vft_pose* pose, char* error, int error_size) {
  (void)error;
  (void)error_size;
  pitch_pose((const pitch_state*)instance, 0.0, pose);
  return 0;
}

static int pitch_advance(void* instance, const vft_controller_input* in, vft_controller_output* out,
                         char* error, int error_size) {
  pitch_state* s = (pitch_state*)instance;
  if (s->mode == 2) {
    snprintf(error, (size_t)error_size, "asked to fail at step %d", in->step);
    return 1;
  }
  s->calls++;
  s->last_force_x = in->total.force[0];
  pitch_pose(s, in->time_s + in->time_step_s, &out->pose);
  out->surface_count = 1;
  snprintf(out->surfaces[0].name, VFT_CONTROLLER_NAME_SIZE, "elevator");
  out->surfaces[0].deflection_rad = 1e-3 * (in->step + 1);
  out->surfaces[0].rate_rad_s = 1e-3 / in->time_step_s;
  return 0;
}

static void pitch_destroy(void* instance) { free(instance); }

static const vft_controller_api pitch_api = {
    VFT_CONTROLLER_ABI_VERSION, "test pitch controller", pitch_create,
    pitch_initial_pose,         pitch_advance,           pitch_destroy};

const vft_controller_api* vft_controller_entry(void) { return &pitch_api; }
