// Export of a surrogate model to DAVE-ML (AIAA S-119): one gridded table per term, on each
// axis's breakpoints refined `refine` times (the reader interpolates linearly, so a finer grid
// follows the cubic more closely), the six outputs CX..Cn as MathML sums of the terms times
// their multipliers, inputs in file units (degrees for angles, non-dimensional rates), tables
// clamped at their ends (extrapolate="neither", as the model's validity box). checkData:
// `check_points` staticShots at grid nodes (where the tables equal the spline exactly), with
// the model's own values and tolerance `check_tolerance`.
#pragma once

#include <filesystem>

#include "surrogate/model.hpp"

namespace vft::surrogate {

struct DavemlExportOptions {
  int refine = 4;
  std::size_t check_points = 20;
  double check_tolerance = 1e-9;
};

void write_daveml(const std::filesystem::path& path, const SurrogateAeroModel& model,
                  const DavemlExportOptions& options = {});

}  // namespace vft::surrogate
