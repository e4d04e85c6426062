#include "sweeps/fourier.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace vft::sweeps {

HarmonicFit fit_first_harmonic(std::span<const double> values, std::span<const double> phases) {
  if (values.size() != phases.size() || values.size() < 3) {
    throw std::invalid_argument("fit_first_harmonic: expected >= 3 values with one phase each");
  }
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < values.size(); ++k) {
    const Eigen::Vector3d basis(1.0, std::sin(phases[k]), std::cos(phases[k]));
    normal += basis * basis.transpose();
    rhs += values[k] * basis;
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
  if (lu.rank() < 3 || std::abs(normal.determinant()) < 1e-12 * std::pow(normal.trace(), 3)) {
    throw std::invalid_argument("fit_first_harmonic: the phases do not span the harmonics");
  }
  const Eigen::Vector3d x = lu.solve(rhs);
  return HarmonicFit{x[0], x[1], x[2]};
}

}  // namespace vft::sweeps
