#pragma once
// A coupled-run file's `[flight] aero_model` (a model file, e.g. a surrogate of the meshed
// aircraft) loaded into its spec: sweeps/ never reads model files (docs/architecture.md), so
// `vft solve --coupled` and `vft compare` load it here, through surrogate/.
#include "sweeps/coupled_run.hpp"

namespace vft::cli {

// Loads spec.aero_model from spec.aero_model_file when that is set; the model file's own errors
// (InputError naming the file and key) otherwise.
void load_coupled_aero_model(sweeps::CoupledRunSpec& spec);

}  // namespace vft::cli
