#include "flightsim/daveml/daveml_thrust_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "core/error.hpp"
#include "core/units.hpp"
#include "flightsim/data_paths.hpp"

namespace vft::flightsim {

using daveml::DavemlModel;

namespace {

// The F-16 propulsion file has 3 inputs and 13 variables: stack buffers are ample.
constexpr std::size_t kThrustStackInputs = 16;
constexpr std::size_t kThrustStackValues = 128;

int input_slot(const DavemlModel& model, const std::string& var_id) {
  const int slot = model.input_index_of(var_id);
  if (slot < 0) {
    throw InputError({model.file(), {}, {}, "thrust mapping"},
                     fmt::format("'{}' is not an input of the model", var_id));
  }
  return slot;
}

}  // namespace

DavemlThrustMapping f16_daveml_thrust_mapping() {
  DavemlThrustMapping m;
  m.altitude_scale = 1.0 / units::ft;
  m.thrust_to_N = units::lbf;
  return m;
}

DavemlThrustModel::DavemlThrustModel(DavemlModel model, const DavemlThrustMapping& mapping)
    : model_(std::move(model)),
      default_inputs_(model_.default_inputs()),
      power_slot_(input_slot(model_, mapping.power_var)),
      mach_slot_(input_slot(model_, mapping.mach_var)),
      altitude_slot_(input_slot(model_, mapping.altitude_var)),
      thrust_index_(model_.index_of(mapping.thrust_var)),
      altitude_scale_(mapping.altitude_scale),
      thrust_to_N_(mapping.thrust_to_N) {
  if (thrust_index_ < 0) {
    throw InputError({model_.file(), {}, {}, "thrust mapping"},
                     fmt::format("'{}' is not a variable of the model", mapping.thrust_var));
  }
  if (default_inputs_.size() > kThrustStackInputs || model_.variable_count() > kThrustStackValues) {
    throw InputError({model_.file(), {}, {}, "thrust mapping"},
                     "the propulsion model is larger than DavemlThrustModel supports (16 inputs, "
                     "128 variables)");
  }
}

double DavemlThrustModel::thrust_N(double power_percent, double mach, double altitude_m) const {
  std::array<double, kThrustStackInputs> inputs;
  std::array<double, kThrustStackValues> values;
  std::copy(default_inputs_.begin(), default_inputs_.end(), inputs.begin());
  inputs[static_cast<std::size_t>(power_slot_)] = power_percent;
  inputs[static_cast<std::size_t>(mach_slot_)] = mach;
  inputs[static_cast<std::size_t>(altitude_slot_)] = altitude_scale_ * altitude_m;
  model_.evaluate(std::span<const double>(inputs.data(), default_inputs_.size()),
                  std::span<double>(values.data(), model_.variable_count()));
  return thrust_to_N_ * values[static_cast<std::size_t>(thrust_index_)];
}

DavemlThrustModel make_f16_daveml_thrust_model() {
  return DavemlThrustModel(DavemlModel::load(f16_data_dir() / "daveml" / "F16_prop.dml"),
                           f16_daveml_thrust_mapping());
}

DavemlEngine::DavemlEngine(DavemlThrustModel thrust, double time_constant_s,
                           double angular_momentum_kg_m2_s)
    : thrust_(std::move(thrust)),
      time_constant_s_(time_constant_s),
      angular_momentum_(angular_momentum_kg_m2_s) {
  if (!(time_constant_s_ > 0)) {
    throw std::invalid_argument("DavemlEngine: the power time constant must be > 0 s");
  }
}

std::string DavemlEngine::name() const {
  const std::string& n = thrust_.model().name();
  return fmt::format("DAVE-ML: {}", n.empty() ? thrust_.model().file() : n);
}

double DavemlEngine::commanded_power(double throttle) const {
  return 100.0 * std::clamp(throttle, 0.0, 1.0);
}

double DavemlEngine::power_rate(double power, double commanded_power) const {
  return (commanded_power - power) / time_constant_s_;
}

double DavemlEngine::thrust_N(double power, double mach, double altitude_m) const {
  return thrust_.thrust_N(power, mach, altitude_m);
}

}  // namespace vft::flightsim
