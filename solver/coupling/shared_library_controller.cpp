#include "solver/coupling/shared_library_controller.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>

#include "solver/coupling/vft_controller.h"

namespace vft::solver {
namespace {

constexpr int kControllerErrorSize = 512;

vft_pose to_c(const RigidPose& p) {
  vft_pose c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c.rotation[3 * i + j] = p.rotation(i, j);
    c.pivot[i] = p.pivot[i];
    c.translation[i] = p.translation[i];
    c.velocity[i] = p.velocity[i];
    c.angular_velocity[i] = p.angular_velocity[i];
  }
  return c;
}

RigidPose from_c(const vft_pose& c) {
  RigidPose p;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.rotation(i, j) = c.rotation[3 * i + j];
    p.pivot[i] = c.pivot[i];
    p.translation[i] = c.translation[i];
    p.velocity[i] = c.velocity[i];
    p.angular_velocity[i] = c.angular_velocity[i];
  }
  return p;
}

void copy_name(char* to, const std::string& from) {
  const std::size_t n = std::min(from.size(), std::size_t{VFT_CONTROLLER_NAME_SIZE - 1});
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}

vft_loads to_c(const std::string& name, const MeshLoads& l) {
  vft_loads c{};
  copy_name(c.name, name);
  for (int i = 0; i < 3; ++i) {
    c.force[i] = l.force[i];
    c.moment[i] = l.moment[i];
  }
  return c;
}

}  // namespace

struct SharedLibraryController::Library {
  std::string path;
  void* handle = nullptr;
  const vft_controller_api* api = nullptr;
  void* instance = nullptr;

  [[noreturn]] void fail(const char* what, const std::array<char, kControllerErrorSize>& e) const {
    throw std::runtime_error(fmt::format("controller {} ({}): {} failed: {}", path,
                                         api->name ? api->name : "?", what,
                                         e.data()[0] != '\0' ? e.data() : "no message"));
  }
};

SharedLibraryController::SharedLibraryController(const std::filesystem::path& library,
                                                 const std::string& options)
    : lib_(std::make_unique<Library>()) {
  lib_->path = library.string();
  // RTLD_LOCAL: the controller's symbols stay its own; RTLD_NOW: a missing symbol fails here.
  lib_->handle = dlopen(lib_->path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib_->handle) {
    const char* why = dlerror();
    throw std::runtime_error(fmt::format("controller library {}: cannot be loaded: {}", lib_->path,
                                         why ? why : "unknown reason"));
  }
  void* entry = dlsym(lib_->handle, "vft_controller_entry");
  if (!entry) {
    dlclose(lib_->handle);
    throw std::runtime_error(
        fmt::format("controller library {}: exports no vft_controller_entry (see vft_controller.h)",
                    lib_->path));
  }
  // dlsym returns an object pointer; POSIX guarantees it converts to a function pointer.
  vft_controller_entry_fn fn = nullptr;
  std::memcpy(&fn, &entry, sizeof fn);
  lib_->api = fn();
  if (!lib_->api || lib_->api->abi_version != VFT_CONTROLLER_ABI_VERSION || !lib_->api->create ||
      !lib_->api->initial_pose || !lib_->api->advance || !lib_->api->destroy) {
    const int version = lib_->api ? lib_->api->abi_version : -1;
    dlclose(lib_->handle);
    throw std::runtime_error(fmt::format(
        "controller library {}: ABI version {} with every function set was expected, the "
        "library gives version {}",
        lib_->path, VFT_CONTROLLER_ABI_VERSION, version));
  }
  std::array<char, kControllerErrorSize> error{};
  if (lib_->api->create(options.c_str(), &lib_->instance, error.data(), kControllerErrorSize) !=
      0) {
    const std::string message = fmt::format("controller {}: create failed: {}", lib_->path,
                                            error[0] != '\0' ? error.data() : "no message");
    dlclose(lib_->handle);
    throw std::runtime_error(message);
  }
}

SharedLibraryController::~SharedLibraryController() {
  if (lib_->api && lib_->api->destroy) lib_->api->destroy(lib_->instance);
  if (lib_->handle) dlclose(lib_->handle);
}

std::string SharedLibraryController::name() const {
  return lib_->api->name ? lib_->api->name : lib_->path;
}

RigidPose SharedLibraryController::initial_pose() {
  vft_pose pose = to_c(RigidPose{});
  std::array<char, kControllerErrorSize> error{};
  if (lib_->api->initial_pose(lib_->instance, &pose, error.data(), kControllerErrorSize) != 0) {
    lib_->fail("initial_pose", error);
  }
  return from_c(pose);
}

ControllerOutput SharedLibraryController::advance(const ControllerInput& at_n) {
  auto in = std::make_unique<vft_controller_input>();  // about 6 kB: not on the stack
  in->step = at_n.step;
  in->time_s = at_n.time_s;
  in->time_step_s = at_n.time_step_s;
  in->freestream_pressure_pa = at_n.freestream_pressure_Pa;
  in->pose = to_c(at_n.pose);
  in->total = to_c("", at_n.total);
  in->component_count = static_cast<int>(
      std::min(at_n.components.size(), std::size_t{VFT_CONTROLLER_MAX_COMPONENTS}));
  for (int k = 0; k < in->component_count; ++k) {
    const auto& c = at_n.components[static_cast<std::size_t>(k)];
    in->components[k] = to_c(c.name, c.loads);
  }
  auto out = std::make_unique<vft_controller_output>();
  out->pose = in->pose;
  out->inlet_mass_flow_kg_s = -1;
  out->nozzle_total_pressure_pa = -1;
  out->nozzle_total_temperature_k = -1;
  std::array<char, kControllerErrorSize> error{};
  if (lib_->api->advance(lib_->instance, in.get(), out.get(), error.data(), kControllerErrorSize) !=
      0) {
    lib_->fail("advance", error);
  }
  ControllerOutput r;
  r.pose = from_c(out->pose);
  const int surfaces = std::clamp(out->surface_count, 0, VFT_CONTROLLER_MAX_SURFACES);
  for (int k = 0; k < surfaces; ++k) {
    const auto& s = out->surfaces[k];
    const std::string name(s.name, strnlen(s.name, VFT_CONTROLLER_NAME_SIZE));
    r.deflections_rad[name] = s.deflection_rad;
    r.deflection_rates_rad_s[name] = s.rate_rad_s;
  }
  if (out->inlet_mass_flow_kg_s >= 0) r.engine.inlet_mass_flow_kg_s = out->inlet_mass_flow_kg_s;
  if (out->nozzle_total_pressure_pa >= 0)
    r.engine.nozzle_total_pressure_Pa = out->nozzle_total_pressure_pa;
  if (out->nozzle_total_temperature_k >= 0)
    r.engine.nozzle_total_temperature_K = out->nozzle_total_temperature_k;
  return r;
}

}  // namespace vft::solver
