#pragma once
// First-harmonic analysis of a periodic coefficient history: the least-squares fit
//   c(t) ~ mean + in_phase sin(phase) + out_of_phase cos(phase)
// over samples at given phases (omega t). For samples evenly spaced over whole cycles this is
// the discrete Fourier coefficient (2/N) sum c sin(phase), (2/N) sum c cos(phase) exactly; the fit
// also takes uneven samples.
#include <span>

namespace vft::sweeps {

struct HarmonicFit {
  double mean = 0;
  double in_phase = 0;      // coefficient of sin(phase): in phase with the motion
  double out_of_phase = 0;  // coefficient of cos(phase): in phase with the rate
};

// values and phases of equal size >= 3, phases spanning enough of a cycle for the 3x3 normal
// equations to be regular; std::invalid_argument otherwise.
[[nodiscard]] HarmonicFit fit_first_harmonic(std::span<const double> values,
                                             std::span<const double> phases);

}  // namespace vft::sweeps
