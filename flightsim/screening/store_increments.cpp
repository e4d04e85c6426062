#include "flightsim/screening/store_increments.hpp"

#include <algorithm>
#include <set>

namespace vft::flightsim::screening {

namespace {

double increment_interpolate(const std::vector<double>& x, const std::vector<double>& y,
                             double at) {
  if (y.empty()) return 0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const auto i = static_cast<std::size_t>(it - x.begin()) - 1;
  const double t = (at - x[i]) / (x[i + 1] - x[i]);
  return y[i] + t * (y[i + 1] - y[i]);
}

std::set<std::string> increment_store_set(const std::vector<StoreLoad>& stores) {
  std::set<std::string> s;
  for (const auto& l : stores) s.insert(l.station + "=" + l.store);
  return s;
}

void increment_add(IncrementValues& a, const IncrementValues& b) {
  a.dCX += b.dCX;
  a.dCZ += b.dCZ;
  a.dCm += b.dCm;
  a.dCY0 += b.dCY0;
  a.dCl0 += b.dCl0;
  a.dCn0 += b.dCn0;
  a.dCY_beta += b.dCY_beta;
  a.dCl_beta += b.dCl_beta;
  a.dCn_beta += b.dCn_beta;
}

}  // namespace

IncrementValues increment_at(const StoreIncrement& inc, double alpha_rad) {
  const auto& x = inc.alpha_rad;
  IncrementValues v;
  v.dCX = increment_interpolate(x, inc.dCX, alpha_rad);
  v.dCZ = increment_interpolate(x, inc.dCZ, alpha_rad);
  v.dCm = increment_interpolate(x, inc.dCm, alpha_rad);
  v.dCY0 = increment_interpolate(x, inc.dCY0, alpha_rad);
  v.dCl0 = increment_interpolate(x, inc.dCl0, alpha_rad);
  v.dCn0 = increment_interpolate(x, inc.dCn0, alpha_rad);
  v.dCY_beta = increment_interpolate(x, inc.dCY_beta, alpha_rad);
  v.dCl_beta = increment_interpolate(x, inc.dCl_beta, alpha_rad);
  v.dCn_beta = increment_interpolate(x, inc.dCn_beta, alpha_rad);
  return v;
}

IncrementValues LoadoutIncrement::at(double alpha_rad) const {
  const auto& x = grid_rad;
  if (x.empty()) return {};
  if (alpha_rad <= x.front()) return grid_values.front();
  if (alpha_rad >= x.back()) return grid_values.back();
  const auto i =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), alpha_rad) - x.begin()) - 1;
  const double t = (alpha_rad - x[i]) / (x[i + 1] - x[i]);
  const IncrementValues& a = grid_values[i];
  const IncrementValues& b = grid_values[i + 1];
  const auto lerp = [t](double u, double w) { return u + t * (w - u); };
  return {lerp(a.dCX, b.dCX),           lerp(a.dCZ, b.dCZ),           lerp(a.dCm, b.dCm),
          lerp(a.dCY0, b.dCY0),         lerp(a.dCl0, b.dCl0),         lerp(a.dCn0, b.dCn0),
          lerp(a.dCY_beta, b.dCY_beta), lerp(a.dCl_beta, b.dCl_beta), lerp(a.dCn_beta, b.dCn_beta)};
}

namespace {

void increment_build_grid(LoadoutIncrement& inc) {
  std::set<double> grid;
  for (const StoreIncrement* p : inc.parts) grid.insert(p->alpha_rad.begin(), p->alpha_rad.end());
  inc.grid_rad.assign(grid.begin(), grid.end());
  inc.grid_values.clear();
  for (const double a : inc.grid_rad) {
    IncrementValues v;
    for (const StoreIncrement* p : inc.parts) increment_add(v, increment_at(*p, a));
    inc.grid_values.push_back(v);
  }
}

}  // namespace

LoadoutIncrement loadout_increment(const std::vector<StoreIncrement>& increments,
                                   const Loadout& loadout) {
  LoadoutIncrement out;
  if (loadout.stores.empty()) {
    out.basis = "clean";
    return out;
  }
  const std::set<std::string> mine = increment_store_set(loadout.stores);
  for (const auto& inc : increments) {
    if (increment_store_set(inc.stores) == mine) {
      out.parts = {&inc};
      out.basis = "given";
      increment_build_grid(out);
      return out;
    }
  }
  for (const auto& load : loadout.stores) {
    const std::string key = load.station + "=" + load.store;
    const auto it = std::find_if(increments.begin(), increments.end(), [&](const auto& inc) {
      return inc.stores.size() == 1 &&
             increment_store_set(inc.stores) == std::set<std::string>{key};
    });
    if (it == increments.end()) {
      out.missing.push_back(key);
    } else {
      out.parts.push_back(&*it);
    }
  }
  // One store with its own data is that store's measured increment, not an estimate.
  if (out.parts.empty()) {
    out.basis = "none";
  } else if (loadout.stores.size() == 1) {
    out.basis = "given";
  } else {
    out.basis = "estimated";
  }
  increment_build_grid(out);
  return out;
}

IncrementedAero::IncrementedAero(std::shared_ptr<const AeroModel> clean, LoadoutIncrement increment)
    : clean_(std::move(clean)), increment_(std::move(increment)) {}

std::string IncrementedAero::name() const {
  return clean_->name() + " + store increments (" + increment_.basis + ")";
}

AeroCoefficients IncrementedAero::evaluate(const AeroInput& in) const {
  AeroCoefficients c = clean_->evaluate(in);
  if (increment_.parts.empty()) return c;
  const IncrementValues d = increment_.at(in.alpha_rad);
  c.CX += d.dCX;
  c.CZ += d.dCZ;
  c.Cm += d.dCm;
  c.CY += d.dCY0 + d.dCY_beta * in.beta_rad;
  c.Cl += d.dCl0 + d.dCl_beta * in.beta_rad;
  c.Cn += d.dCn0 + d.dCn_beta * in.beta_rad;
  return c;
}

AeroJacobian IncrementedAero::jacobian(const AeroInput& in) const {
  AeroJacobian j = clean_->jacobian(in);
  if (increment_.parts.empty()) return j;
  // The increments' own derivatives: beta exactly, alpha by a central difference of the
  // piecewise-linear tables (1e-4 rad, as finite_difference_jacobian).
  const IncrementValues d = increment_.at(in.alpha_rad);
  const int beta = static_cast<int>(AeroVariable::beta);
  j(1, beta) += d.dCY_beta;
  j(3, beta) += d.dCl_beta;
  j(5, beta) += d.dCn_beta;
  const double h = 1e-4;
  const IncrementValues hi = increment_.at(in.alpha_rad + h);
  const IncrementValues lo = increment_.at(in.alpha_rad - h);
  const int alpha = static_cast<int>(AeroVariable::alpha);
  const double b = in.beta_rad;
  j(0, alpha) += (hi.dCX - lo.dCX) / (2 * h);
  j(1, alpha) += (hi.dCY0 - lo.dCY0 + b * (hi.dCY_beta - lo.dCY_beta)) / (2 * h);
  j(2, alpha) += (hi.dCZ - lo.dCZ) / (2 * h);
  j(3, alpha) += (hi.dCl0 - lo.dCl0 + b * (hi.dCl_beta - lo.dCl_beta)) / (2 * h);
  j(4, alpha) += (hi.dCm - lo.dCm) / (2 * h);
  j(5, alpha) += (hi.dCn0 - lo.dCn0 + b * (hi.dCn_beta - lo.dCn_beta)) / (2 * h);
  return j;
}

SummedAero::SummedAero(std::shared_ptr<const AeroModel> clean, SourcedIncrement increment)
    : clean_(std::move(clean)), increment_(std::move(increment)) {}

std::string SummedAero::name() const {
  return clean_->name() + " + store increments (" + increment_.description + ")";
}

AeroCoefficients SummedAero::evaluate(const AeroInput& in) const {
  AeroCoefficients c = clean_->evaluate(in);
  if (!increment_.increment) return c;
  const AeroCoefficients d = increment_.increment->evaluate(in);
  c.CX += d.CX;
  c.CY += d.CY;
  c.CZ += d.CZ;
  c.Cl += d.Cl;
  c.Cm += d.Cm;
  c.Cn += d.Cn;
  return c;
}

AeroJacobian SummedAero::jacobian(const AeroInput& in) const {
  AeroJacobian j = clean_->jacobian(in);
  if (increment_.increment) j += increment_.increment->jacobian(in);
  return j;
}

}  // namespace vft::flightsim::screening
