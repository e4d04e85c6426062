#include "cli/coupled_aero_model.hpp"

#include "surrogate/model_file.hpp"

namespace vft::cli {

void load_coupled_aero_model(sweeps::CoupledRunSpec& spec) {
  if (spec.aero_model_file.empty()) return;
  spec.aero_model = surrogate::read_aero_model_file(spec.aero_model_file);
}

}  // namespace vft::cli
