// Export of a B-spline surrogate model to a JSBSim <aerodynamics> section (XML): body axes
// X, Y, Z (forces, lbf) and ROLL, PITCH, YAW (moments, ft lbf), one <function> per term,
//   qbar S [b | cbar] [multiplier] table(inputs)
// with JSBSim's property names (aero/qbar-psf, metrics/Sw-sqft, metrics/bw-ft, metrics/cbarw-ft,
// aero/alpha-rad, aero/beta-rad, velocities/mach, fcs/elevator-pos-rad, ...; a rate multiplier
// p_hat = p b / 2V is aero/bi2vel times velocities/p-aero-rad_sec, q_hat aero/ci2vel times
// velocities/q-aero-rad_sec). Each term's table holds the term's values on its axes'
// breakpoints refined `refine` times (JSBSim interpolates linearly and clamps at the table's
// ends, as the model clamps at its validity box), in radians and Mach. The coefficients are
// non-dimensional, so qbar in psf and S in ft^2 give lbf. Terms of more than three axes have no
// JSBSim table (std::invalid_argument). The moment reference point is the model's: the section
// says it in a comment, for the aircraft file's AERORP.
#pragma once

#include <filesystem>
#include <string>

#include "surrogate/model.hpp"

namespace vft::surrogate {

struct JsbsimExportOptions {
  int refine = 4;
};

// The JSBSim property of an input (std::invalid_argument for one JSBSim has no property for).
std::string jsbsim_property(AeroVariable v);

std::string jsbsim_aerodynamics(const SurrogateAeroModel& model,
                                const JsbsimExportOptions& options = {});
// Written under a temporary name and renamed.
void write_jsbsim(const std::filesystem::path& path, const SurrogateAeroModel& model,
                  const JsbsimExportOptions& options = {});

}  // namespace vft::surrogate
