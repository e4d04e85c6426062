#include "flightsim/aero/stevens_lewis_aero.hpp"

#include <cmath>

#include "core/units.hpp"
#include "flightsim/data_paths.hpp"

namespace vft::flightsim {

namespace {

using T = StevensLewisAeroTables;

constexpr double kCzBetaDegrees = StevensLewisAero::kCzBetaDegrees;
constexpr double kAileronDeg = StevensLewisAero::kAileronDeg;
constexpr double kRudderDeg = StevensLewisAero::kRudderDeg;
constexpr double kCzElevator = StevensLewisAero::kCzElevator;
constexpr double kCyBeta = StevensLewisAero::kCyBeta;
constexpr double kCyAileron = StevensLewisAero::kCyAileron;
constexpr double kCyRudder = StevensLewisAero::kCyRudder;
// d(degrees)/d(radian), for the Jacobian's chain rule.
constexpr double kDegPerRad = 1.0 / units::deg;

using Located = StevensLewisLocated;

Located locate_inputs(const AeroInput& in) {
  Located x;
  const double alpha_deg = units::to_deg(in.alpha_rad);
  x.beta_deg = units::to_deg(in.beta_rad);
  x.el_deg = units::to_deg(in.controls.elevator_rad);
  x.ail = units::to_deg(in.controls.aileron_rad) / kAileronDeg;
  x.rdr = units::to_deg(in.controls.rudder_rad) / kRudderDeg;
  x.sign_beta = x.beta_deg < 0 ? -1.0 : 1.0;
  x.alpha = locate(T::alpha_deg, alpha_deg);
  x.el = locate(T::elevator_deg, x.el_deg);
  x.abs_beta = locate(T::abs_beta_deg, std::fabs(x.beta_deg));
  x.beta = locate(T::beta_deg, x.beta_deg);
  return x;
}

double beta_factor(double beta_deg) {
  const double b = beta_deg / kCzBetaDegrees;
  return 1.0 - b * b;
}

}  // namespace

ReferenceGeometry stevens_lewis_f16_reference() {
  ReferenceGeometry r;
  r.area_m2 = 300.0 * units::ft2;
  r.span_m = 30.0 * units::ft;
  r.chord_m = 11.32 * units::ft;
  r.moment_reference_m = Eigen::Vector3d::Zero();
  return r;
}

StevensLewisAero::StevensLewisAero(StevensLewisTables listing)
    : StevensLewisAero(listing, f16_data_dir() / "stevens_lewis") {}

StevensLewisAero::StevensLewisAero(StevensLewisTables listing, const std::filesystem::path& dir)
    : listing_(listing),
      tables_(StevensLewisAeroTables::load(dir, listing)),
      packed_(pack(tables_)),
      reference_(stevens_lewis_f16_reference()) {}

StevensLewisAero::PackedTables StevensLewisAero::pack(const StevensLewisAeroTables& t) {
  PackedTables p{};
  for (std::size_t i = 0; i < p.cx_cm.size(); ++i) p.cx_cm[i] = {t.CX[i], t.CM[i]};
  for (std::size_t i = 0; i < p.cl_cn.size(); ++i) p.cl_cn[i] = {t.CL[i], t.CN[i]};
  for (std::size_t i = 0; i < p.lateral.size(); ++i) {
    p.lateral[i] = {t.DLDA[i], t.DLDR[i], t.DNDA[i], t.DNDR[i]};
  }
  for (std::size_t i = 0; i < p.alpha.size(); ++i) {
    for (std::size_t j = 0; j < T::kDamping; ++j) p.alpha[i][j] = t.damping[i * T::kDamping + j];
    p.alpha[i][T::kDamping] = t.CZ0[i];
  }
  return p;
}

std::string StevensLewisAero::name() const {
  return listing_ == StevensLewisTables::daveml_morelli
             ? "Stevens-Lewis F-16 (NASA DAVE-ML / Morelli tables)"
             : "Stevens-Lewis F-16 (3rd edition tables)";
}

AeroCoefficients StevensLewisAero::evaluate(const AeroInput& in) const {
  const Located x = locate_inputs(in);
  const StevensLewisCoefficients b = build_up(x, in.p_hat, in.q_hat, in.r_hat);
  AeroCoefficients c;
  c.CX = b.CX;
  c.CY = b.CY;
  c.CZ = b.CZ;
  c.Cl = b.Cl;
  c.Cm = b.Cm;
  c.Cn = b.Cn;
  c.reference = reference_;
  return c;
}

AeroJacobian StevensLewisAero::jacobian(const AeroInput& in) const {
  const Located x = locate_inputs(in);
  const T& t = tables_;
  std::array<double, T::kDamping> d, dd;  // damping values and their alpha slopes (per deg)
  for (int i = 0; i < T::kDamping; ++i) {
    d[i] = interpolate(t.damping.data() + i, T::kDamping, x.alpha);
    dd[i] = slope(t.damping.data() + i, T::kDamping, x.alpha);
  }
  const ValueAndSlopes cx = interpolate_with_slopes(t.CX.data(), T::kElevator, x.alpha, x.el);
  const ValueAndSlopes cm = interpolate_with_slopes(t.CM.data(), T::kElevator, x.alpha, x.el);
  const double cz0 = interpolate(t.CZ0.data(), 1, x.alpha);
  const double dcz0 = slope(t.CZ0.data(), 1, x.alpha);
  // CL, CN: d(sign * f(|beta|))/d beta = f'(|beta|), sign^2 = 1.
  const ValueAndSlopes cl = interpolate_with_slopes(t.CL.data(), T::kAbsBeta, x.alpha, x.abs_beta);
  const ValueAndSlopes cn = interpolate_with_slopes(t.CN.data(), T::kAbsBeta, x.alpha, x.abs_beta);
  const ValueAndSlopes lda = interpolate_with_slopes(t.DLDA.data(), T::kBeta, x.alpha, x.beta);
  const ValueAndSlopes ldr = interpolate_with_slopes(t.DLDR.data(), T::kBeta, x.alpha, x.beta);
  const ValueAndSlopes nda = interpolate_with_slopes(t.DNDA.data(), T::kBeta, x.alpha, x.beta);
  const ValueAndSlopes ndr = interpolate_with_slopes(t.DNDR.data(), T::kBeta, x.alpha, x.beta);

  enum Row { CX, CY, CZ, Cl, Cm, Cn };
  AeroJacobian j = AeroJacobian::Zero();
  const auto col = [](AeroVariable v) { return static_cast<int>(v); };
  const int alpha = col(AeroVariable::alpha), beta = col(AeroVariable::beta);
  const int el = col(AeroVariable::elevator), ail = col(AeroVariable::aileron);
  const int rdr = col(AeroVariable::rudder);
  const int p = col(AeroVariable::p_hat), q = col(AeroVariable::q_hat);
  const int r = col(AeroVariable::r_hat);

  // Table slopes are per degree; inputs are radians.
  j(CX, alpha) = kDegPerRad * (cx.d_row + in.q_hat * dd[T::CXq]);
  j(CY, alpha) = kDegPerRad * (dd[T::CYr] * in.r_hat + dd[T::CYp] * in.p_hat);
  j(CZ, alpha) = kDegPerRad * (dcz0 * beta_factor(x.beta_deg) + in.q_hat * dd[T::CZq]);
  j(Cl, alpha) = kDegPerRad * (cl.d_row * x.sign_beta + lda.d_row * x.ail + ldr.d_row * x.rdr +
                               dd[T::Clr] * in.r_hat + dd[T::Clp] * in.p_hat);
  j(Cm, alpha) = kDegPerRad * (cm.d_row + in.q_hat * dd[T::Cmq]);
  j(Cn, alpha) = kDegPerRad * (cn.d_row * x.sign_beta + nda.d_row * x.ail + ndr.d_row * x.rdr +
                               dd[T::Cnr] * in.r_hat + dd[T::Cnp] * in.p_hat);

  j(CY, beta) = kDegPerRad * kCyBeta;
  j(CZ, beta) = kDegPerRad * cz0 * (-2.0 * x.beta_deg / (kCzBetaDegrees * kCzBetaDegrees));
  j(Cl, beta) = kDegPerRad * (cl.d_col + lda.d_col * x.ail + ldr.d_col * x.rdr);
  j(Cn, beta) = kDegPerRad * (cn.d_col + nda.d_col * x.ail + ndr.d_col * x.rdr);

  j(CX, el) = kDegPerRad * cx.d_col;
  j(CZ, el) = kDegPerRad * kCzElevator;
  j(Cm, el) = kDegPerRad * cm.d_col;

  j(CY, ail) = kDegPerRad * kCyAileron / kAileronDeg;
  j(Cl, ail) = kDegPerRad * lda.value / kAileronDeg;
  j(Cn, ail) = kDegPerRad * nda.value / kAileronDeg;

  j(CY, rdr) = kDegPerRad * kCyRudder / kRudderDeg;
  j(Cl, rdr) = kDegPerRad * ldr.value / kRudderDeg;
  j(Cn, rdr) = kDegPerRad * ndr.value / kRudderDeg;

  j(CY, p) = d[T::CYp];
  j(Cl, p) = d[T::Clp];
  j(Cn, p) = d[T::Cnp];
  j(CX, q) = d[T::CXq];
  j(CZ, q) = d[T::CZq];
  j(Cm, q) = d[T::Cmq];
  j(CY, r) = d[T::CYr];
  j(Cl, r) = d[T::Clr];
  j(Cn, r) = d[T::Cnr];
  return j;
}

}  // namespace vft::flightsim
