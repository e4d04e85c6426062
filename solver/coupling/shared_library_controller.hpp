#pragma once
// A user's controller in a shared library (the C ABI of solver/coupling/vft_controller.h),
// loaded with dlopen and seen by the time loop as an ExternalController. Every rank loads the
// library and calls it with the same (summed) loads, so a deterministic controller gives every
// rank the same motion.
#include <filesystem>
#include <memory>
#include <string>

#include "solver/coupling/external_controller.hpp"

namespace vft::solver {

class SharedLibraryController : public ExternalController {
 public:
  // Loads `library` and creates its controller with `options`. std::runtime_error naming the
  // library when it cannot be loaded, has no vft_controller_entry, was built for another ABI
  // version, or its create fails (with the controller's message).
  SharedLibraryController(const std::filesystem::path& library, const std::string& options);
  ~SharedLibraryController() override;
  SharedLibraryController(const SharedLibraryController&) = delete;
  SharedLibraryController& operator=(const SharedLibraryController&) = delete;

  [[nodiscard]] std::string name() const override;
  [[nodiscard]] RigidPose initial_pose() override;
  ControllerOutput advance(const ControllerInput& at_n) override;

 private:
  struct Library;
  std::unique_ptr<Library> lib_;
};

}  // namespace vft::solver
