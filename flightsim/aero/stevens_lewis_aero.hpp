// The Stevens, Lewis & Johnson F-16 aerodynamic model (Aircraft Control and Simulation, 3rd ed.,
// Sec. 3.5 subroutine F and App. A.8; data from NASA TP-1538), behind vft's AeroModel:
//   CX = CX(alpha, el) + CXq q_hat
//   CY = -0.02 beta + 0.021 ail/20 + 0.086 rdr/30 + CYr r_hat + CYp p_hat
//   CZ = CZ0(alpha) (1 - (beta/57.3)^2) - 0.19 el/25 + CZq q_hat
//   Cl = CL(alpha, beta) + DLDA ail/20 + DLDR rdr/30 + Clr r_hat + Clp p_hat
//   Cm = CM(alpha, el) + Cmq q_hat
//   Cn = CN(alpha, beta) + DNDA ail/20 + DNDR rdr/30 + Cnr r_hat + Cnp p_hat
// with angles in degrees inside the tables (alpha, beta, el, ail, rdr) and the rates
// non-dimensional (the book's cbar q/(2VT), b p/(2VT), b r/(2VT) are AeroInput's q_hat, p_hat,
// r_hat). Moments are about the 0.35 cbar reference point: the book's cg transfer terms
// CZ (xcgr - xcg) and -CY (xcgr - xcg) cbar/b are the simulator's moment transfer, not the
// model's. Outside the tables' range (alpha -10..45, beta +-30, el +-24 deg) the book's
// routines extrapolate linearly and so does this model.
//
// The model depends on nothing else: Mach, altitude, alpha_dot_hat, flaps, speed brake and the
// configuration's stores do not enter (the low-fidelity model is the clean aircraft), and their
// Jacobian columns are zero.
//
// evaluate() is for the 6-DoF's inner loop: fixed arrays, four axis locations shared by all
// tables, no allocation. It reproduces the book's subroutine F coefficients, so with the book's
// settings (model_constants.json: 1/m = 1.57e-3 1/slug, g = 32.17, rounded c1..c9, xcg = 0.4)
// the equations of motion give Table 3.5-2.
#pragma once

#include <filesystem>
#include <string>

#include "core/aero_model.hpp"
#include "flightsim/aero/stevens_lewis_tables.hpp"

namespace vft::flightsim {

// The inputs in the book's units and where they fall on the four table axes: located once and
// shared by every table.
struct StevensLewisLocated {
  double beta_deg, el_deg, ail, rdr;  // ail, rdr: the book's DAIL = AIL/20, DRDR = RDR/30
  double sign_beta;                   // SIGN(1.0, BETA), +1 at zero
  BookPoint alpha, el, abs_beta, beta;
};

// The six coefficients about the moment reference (no reference geometry attached).
struct StevensLewisCoefficients {
  double CX, CY, CZ, Cl, Cm, Cn;
};

class StevensLewisAero : public vft::AeroModel {
 public:
  // Loads the tables from `dir` (default data/aircraft/f16/stevens_lewis); InputError for a
  // missing or malformed file.
  explicit StevensLewisAero(StevensLewisTables listing = StevensLewisTables::book_3rd_edition);
  StevensLewisAero(StevensLewisTables listing, const std::filesystem::path& dir);

  std::string name() const override;
  // S = 300 ft^2, b = 30 ft, cbar = 11.32 ft, moment reference at the datum, which for this
  // model is the 0.35 cbar point.
  ReferenceGeometry reference() const override { return reference_; }
  AeroCoefficients evaluate(const AeroInput& in) const override;

  // Analytic: the tables are piecewise (bi)linear, so the derivatives are the slopes of the
  // intervals the book's routine interpolates in. At a breakpoint that is the interval above it
  // (increasing alpha, el, beta; for CL and CN increasing |beta|, i.e. away from zero sideslip),
  // except at the last breakpoint of an axis and beyond, where it is the end interval.
  AeroJacobian jacobian(const AeroInput& in) const override;

  // The build-up equations at located inputs: what evaluate() computes after locating its
  // inputs (evaluate() calls it), inline for the fused F-16 step (vehicle/fused_f16_step.hpp).
  StevensLewisCoefficients build_up(const StevensLewisLocated& x, double p_hat, double q_hat,
                                    double r_hat) const;

  // The book's normalisations and slopes (kCzBetaDegrees: the book's CZ uses (BETA/57.3)**2
  // with BETA in degrees, 57.3 as printed, not 180/pi).
  static constexpr double kCzBetaDegrees = 57.3;
  static constexpr double kAileronDeg = 20.0;  // DAIL = AIL/20
  static constexpr double kRudderDeg = 30.0;   // DRDR = RDR/30
  static constexpr double kCzElevator = -0.19 / 25.0;
  static constexpr double kCyBeta = -0.02;
  static constexpr double kCyAileron = 0.021;
  static constexpr double kCyRudder = 0.086;

  StevensLewisTables listing() const { return listing_; }
  const StevensLewisAeroTables& tables() const { return tables_; }

 private:
  using T = StevensLewisAeroTables;
  // The tables interleaved by their axes for evaluate() (interpolate_each in table_lookup.hpp):
  // the same values, looked up with shared index arithmetic.
  struct PackedTables {
    std::array<std::array<double, 2>, T::kAlpha * T::kElevator> cx_cm;  // CX, CM
    std::array<std::array<double, 2>, T::kAlpha * T::kAbsBeta> cl_cn;   // CL, CN
    std::array<std::array<double, 4>, T::kAlpha * T::kBeta> lateral;    // DLDA, DLDR, DNDA, DNDR
    std::array<std::array<double, T::kDamping + 1>, T::kAlpha> alpha;   // damping, then CZ0
  };
  static PackedTables pack(const StevensLewisAeroTables& t);

  StevensLewisTables listing_;
  StevensLewisAeroTables tables_;
  PackedTables packed_;
  ReferenceGeometry reference_;
};

inline StevensLewisCoefficients StevensLewisAero::build_up(const StevensLewisLocated& x,
                                                           double p_hat, double q_hat,
                                                           double r_hat) const {
  // The packed tables: the same interpolations as interpolate() on each of tables_'s, bit for bit.
  const auto d = interpolate_each(packed_.alpha.data(), x.alpha);  // damping, CZ0
  const auto cxm = interpolate_each(packed_.cx_cm.data(), T::kElevator, x.alpha, x.el);
  const auto cln = interpolate_each(packed_.cl_cn.data(), T::kAbsBeta, x.alpha, x.abs_beta);
  const auto lat = interpolate_each(packed_.lateral.data(), T::kBeta, x.alpha, x.beta);
  enum { DLDA, DLDR, DNDA, DNDR };
  const double b = x.beta_deg / kCzBetaDegrees;
  StevensLewisCoefficients c;
  c.CX = cxm[0] + q_hat * d[T::CXq];
  c.CY = kCyBeta * x.beta_deg + kCyAileron * x.ail + kCyRudder * x.rdr +
         (d[T::CYr] * r_hat + d[T::CYp] * p_hat);
  c.CZ = d[T::kDamping] * (1.0 - b * b) + kCzElevator * x.el_deg + q_hat * d[T::CZq];
  c.Cl = cln[0] * x.sign_beta + lat[DLDA] * x.ail + lat[DLDR] * x.rdr +
         (d[T::Clr] * r_hat + d[T::Clp] * p_hat);
  c.Cm = cxm[1] + q_hat * d[T::Cmq];
  c.Cn = cln[1] * x.sign_beta + lat[DNDA] * x.ail + lat[DNDR] * x.rdr +
         (d[T::Cnr] * r_hat + d[T::Cnp] * p_hat);
  return c;
}

// The reference geometry of the book's F-16, SI.
ReferenceGeometry stevens_lewis_f16_reference();

}  // namespace vft::flightsim
