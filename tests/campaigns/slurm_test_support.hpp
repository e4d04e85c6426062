// What the SLURM tests share: whether the local SLURM answers (scripts/slurm-local; `make test`
// starts it), the job ids `vft campaign submit` prints, and waiting for a job to leave the queue.
#pragma once

#include <chrono>
#include <cstdlib>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "campaigns/subprocess.hpp"

namespace vft::campaigns::testing {

inline bool slurm_running() {
  const CapturedRun run = run_capturing({"sinfo", "-h", "-o", "%T"});
  return run.status.ok() && !run.output.empty();
}

inline std::string slurm_skip_reason() {
  const char* conf = std::getenv("SLURM_CONF");
  return std::string("no SLURM answers (SLURM_CONF=") + (conf ? conf : "") +
         "): start it with scripts/slurm-local (make test does)";
}

// Waits until SLURM no longer lists the job (array tasks included); false on timeout.
inline bool wait_for_job(const std::string& id, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const CapturedRun q = run_capturing({"squeue", "-h", "-j", id, "-o", "%i"});
    if (q.status.ok() && q.output.find_first_not_of(" \n") == std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  return false;
}

// {array job, ingest job} from `vft campaign submit`'s report; empty when it has none.
inline std::vector<std::string> job_ids(const std::string& submit_output) {
  const std::regex re(R"(array job (\d+) .* ingest job (\d+))");
  std::smatch m;
  if (!std::regex_search(submit_output, m, re)) return {};
  return {m[1], m[2]};
}

}  // namespace vft::campaigns::testing
