// The vft executable run as a user's shell runs it, for the CLI tests.
#pragma once

#include <string>

#include "tests/support/run_command.hpp"

namespace vft::testing {

// `vft args`, capturing stdout and stderr together, or stderr only.
inline CommandResult run_vft(const std::string& args, bool stderr_only = false) {
  return run_command(std::string(VFT_EXECUTABLE) + " " + args +
                     (stderr_only ? " 2>&1 >/dev/null" : " 2>&1"));
}

}  // namespace vft::testing
