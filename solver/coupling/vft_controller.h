/* The C ABI of a user controller for vft's coupled runs (docs/coupled.md "Bring your own
 * controller"). A shared library exports one function,
 *
 *   const struct vft_controller_api* vft_controller_entry(void);
 *
 * returning a table of function pointers that stays valid while the library is loaded. vft calls
 * `create` once with the options string of the run (may be empty), `initial_pose` once, then
 * `advance` every physical time step, and `destroy` at the end. A function returns 0 on success;
 * any other value stops the run with the message the controller wrote into `error` (at most
 * error_size bytes, NUL-terminated).
 *
 * Plain C: fixed-size structs of doubles, no allocation across the boundary. Frames and units as
 * in solver/coupling/external_controller.hpp: SI, the mesh's axes and coordinates; rotation is a
 * row-major 3x3 matrix (x = R (X - pivot) + pivot + translation). VFT_CONTROLLER_ABI_VERSION
 * changes whenever a struct changes; vft refuses a library built against another version. */
#ifndef VFT_CONTROLLER_H
#define VFT_CONTROLLER_H

#ifdef __cplusplus
extern "C" {
#endif

#define VFT_CONTROLLER_ABI_VERSION 1
#define VFT_CONTROLLER_MAX_COMPONENTS 32
#define VFT_CONTROLLER_MAX_SURFACES 8
#define VFT_CONTROLLER_NAME_SIZE 64

typedef struct vft_pose {
  double rotation[9]; /* row-major */
  double pivot[3];
  double translation[3];
  double velocity[3];         /* of the translation (m/s) */
  double angular_velocity[3]; /* rad/s, mesh axes */
} vft_pose;

typedef struct vft_loads {
  char name[VFT_CONTROLLER_NAME_SIZE]; /* component group or wall marker ("" for the total) */
  double force[3];                     /* N */
  double moment[3];                    /* N m about the moving moment reference point */
} vft_loads;

typedef struct vft_controller_input {
  int step;
  double time_s;
  double time_step_s;
  double freestream_pressure_pa;
  vft_pose pose;
  vft_loads total;
  int component_count;
  vft_loads components[VFT_CONTROLLER_MAX_COMPONENTS];
} vft_controller_input;

typedef struct vft_surface {
  char name[VFT_CONTROLLER_NAME_SIZE];
  double deflection_rad;
  double rate_rad_s;
} vft_surface;

typedef struct vft_controller_output {
  vft_pose pose; /* at t^(n+1) */
  int surface_count;
  vft_surface surfaces[VFT_CONTROLLER_MAX_SURFACES];
  /* Engine boundary values; a negative value leaves the boundary as the case set it. */
  double inlet_mass_flow_kg_s;
  double nozzle_total_pressure_pa;
  double nozzle_total_temperature_k;
} vft_controller_output;

typedef struct vft_controller_api {
  int abi_version; /* VFT_CONTROLLER_ABI_VERSION */
  const char* name;
  /* *instance receives the controller's own state (any pointer). */
  int (*create)(const char* options, void** instance, char* error, int error_size);
  int (*initial_pose)(void* instance, vft_pose* pose, char* error, int error_size);
  int (*advance)(void* instance, const vft_controller_input* at_n, vft_controller_output* out,
                 char* error, int error_size);
  void (*destroy)(void* instance);
} vft_controller_api;

typedef const vft_controller_api* (*vft_controller_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* VFT_CONTROLLER_H */
