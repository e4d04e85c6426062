#include "surrogate/suggest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/units.hpp"

namespace vft::surrogate {

namespace {

std::vector<double> sug_axis(std::pair<double, double> r, int n) {
  if (r.second == r.first || n < 2) return {r.first};
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(r.first + (r.second - r.first) * i / (n - 1));
  return v;
}

// A condition in units of the envelope's extent per axis (1 for a degenerate axis).
struct SugScale {
  double alpha, beta, mach;
};

double sug_distance(const SugScale& s, double a0, double b0, double m0, double a1, double b1,
                    double m1) {
  const double da = (a0 - a1) / s.alpha, db = (b0 - b1) / s.beta, dm = (m0 - m1) / s.mach;
  return std::sqrt(da * da + db * db + dm * dm);
}

// Ranges of each coefficient over the points (0 where none).
std::array<double, kCoefficientCount> sug_ranges(const Dataset& data) {
  std::array<double, kCoefficientCount> lo, hi, r{};
  lo.fill(INFINITY);
  hi.fill(-INFINITY);
  for (const StaticPoint& p : data.points) {
    for (std::size_t c = 0; c < kCoefficientCount; ++c) {
      if (!std::isfinite(p.value[c])) continue;
      lo[c] = std::min(lo[c], p.value[c]);
      hi[c] = std::max(hi[c], p.value[c]);
    }
  }
  for (std::size_t c = 0; c < kCoefficientCount; ++c) r[c] = hi[c] > lo[c] ? hi[c] - lo[c] : 0.0;
  return r;
}

std::string sug_number(double v) {
  // Short, exact enough for a case condition (1e-6 deg, 1e-6 Mach), no "-0".
  std::string s = fmt::format("{:.6f}", std::fabs(v) < 5e-7 ? 0.0 : v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s += '0';
  return s;
}

std::string sug_toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string sug_path(const std::filesystem::path& p, const std::filesystem::path& dir) {
  if (p.is_absolute() && !dir.empty()) return std::filesystem::proximate(p, dir).string();
  return p.string();
}

}  // namespace

std::vector<SuggestedCase> suggest_cases(const ModelSpec& spec, const Dataset& data,
                                         const FitOptions& options, const Envelope& env,
                                         const SuggestOptions& sg, const GaussianProcessModel* gp) {
  for (const auto& [name, r] :
       {std::pair{"alpha", env.alpha}, std::pair{"beta", env.beta}, std::pair{"Mach", env.mach}}) {
    if (!(r.first <= r.second) || !std::isfinite(r.first) || !std::isfinite(r.second)) {
      throw std::invalid_argument(fmt::format("suggest: the {} range is empty or inverted", name));
    }
  }
  if (sg.count == 0) throw std::invalid_argument("suggest: ask for at least one case");
  if (data.points.empty()) throw std::invalid_argument("suggest: no data points");
  const SugScale scale{
      env.alpha.second > env.alpha.first ? env.alpha.second - env.alpha.first : 1.0,
      env.beta.second > env.beta.first ? env.beta.second - env.beta.first : 1.0,
      env.mach.second > env.mach.first ? env.mach.second - env.mach.first : 1.0};
  // Candidates: grid nodes not already among the data's conditions (deflections aside).
  std::vector<SuggestedCase> cand;
  for (double a : sug_axis(env.alpha, sg.grid)) {
    for (double b : sug_axis(env.beta, sg.grid)) {
      for (double m : sug_axis(env.mach, sg.grid)) {
        bool known = false;
        for (const StaticPoint& p : data.points) {
          if (sug_distance(scale, a, b, m, p.input.alpha_rad, p.input.beta_rad, p.input.mach) <
              1e-9) {
            known = true;
            break;
          }
        }
        if (!known) cand.push_back({a, b, m, 0});
      }
    }
  }
  if (cand.size() < sg.count) {
    throw std::invalid_argument(
        fmt::format("suggest: {} cases asked, the envelope's grid has {} new conditions "
                    "(a finer --grid or a larger envelope)",
                    sg.count, cand.size()));
  }
  const auto range = sug_ranges(data);
  std::vector<SuggestedCase> chosen;
  std::vector<bool> taken(cand.size(), false);

  if (sg.method == SuggestMethod::gp_variance) {
    std::optional<GaussianProcessModel> fitted;
    if (gp == nullptr) {
      ModelSpec s = spec;
      s.family = ModelFamily::gaussian_process;
      fitted = fit_gaussian_process(s, data, options.gp);
      gp = &*fitted;
    }
    std::vector<AeroInput> in(cand.size());
    for (std::size_t i = 0; i < cand.size(); ++i) {
      in[i].alpha_rad = cand[i].alpha_rad;
      in[i].beta_rad = cand[i].beta_rad;
      in[i].mach = cand[i].mach;
    }
    std::vector<Eigen::MatrixXd> cov;
    for (int c = 0; c < kCoefficientCount; ++c) {
      if (range[static_cast<std::size_t>(c)] > 0) cov.push_back(gp->posterior_covariance(c, in));
    }
    std::vector<double> weights;
    for (int c = 0; c < kCoefficientCount; ++c) {
      if (range[static_cast<std::size_t>(c)] > 0) {
        weights.push_back(1.0 / range[static_cast<std::size_t>(c)]);
      }
    }
    while (chosen.size() < sg.count) {
      std::size_t best = cand.size();
      double best_score = -1;
      for (std::size_t i = 0; i < cand.size(); ++i) {
        if (taken[i]) continue;
        double s = 0;
        for (std::size_t k = 0; k < cov.size(); ++k) {
          const auto ii = static_cast<Eigen::Index>(i);
          s += weights[k] * std::sqrt(std::max(cov[k](ii, ii), 0.0));
        }
        if (s > best_score) {
          best_score = s;
          best = i;
        }
      }
      taken[best] = true;
      chosen.push_back(cand[best]);
      chosen.back().score = best_score;
      // Condition every coefficient's process on the chosen case (a rank-one update).
      const auto j = static_cast<Eigen::Index>(best);
      for (Eigen::MatrixXd& c : cov) {
        const double cjj = c(j, j);
        if (!(cjj > 1e-300)) continue;
        const Eigen::VectorXd col = c.col(j);
        c.noalias() -= col * col.transpose() / cjj;
      }
    }
    return chosen;
  }

  // Cross-validation error at the data, carried to the candidates.
  std::vector<double> err;
  cross_validate(spec, data, options, sg.folds, &err);
  std::vector<double> nearest(cand.size(), INFINITY), carried(cand.size(), 0.0);
  for (std::size_t i = 0; i < cand.size(); ++i) {
    std::vector<std::pair<double, double>> d;  // distance, error
    for (std::size_t p = 0; p < data.points.size(); ++p) {
      const auto& x = data.points[p].input;
      d.push_back({sug_distance(scale, cand[i].alpha_rad, cand[i].beta_rad, cand[i].mach,
                                x.alpha_rad, x.beta_rad, x.mach),
                   err[p]});
    }
    const std::size_t k = std::min<std::size_t>(4, d.size());
    std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
    double wsum = 0, esum = 0;
    for (std::size_t q = 0; q < k; ++q) {
      const double w = 1.0 / std::max(d[q].first, 1e-9);
      wsum += w;
      esum += w * d[q].second;
    }
    carried[i] = esum / wsum;
    nearest[i] = d[0].first;
  }
  while (chosen.size() < sg.count) {
    std::size_t best = cand.size();
    double best_score = -1;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      if (taken[i]) continue;
      const double s = carried[i] * nearest[i];
      if (s > best_score) {
        best_score = s;
        best = i;
      }
    }
    taken[best] = true;
    chosen.push_back(cand[best]);
    chosen.back().score = best_score;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      nearest[i] = std::min(
          nearest[i], sug_distance(scale, cand[i].alpha_rad, cand[i].beta_rad, cand[i].mach,
                                   cand[best].alpha_rad, cand[best].beta_rad, cand[best].mach));
    }
  }
  return chosen;
}

std::string suggestion_campaign_text(const CampaignTemplate& t,
                                     const std::vector<SuggestedCase>& cases,
                                     const std::string& header_comment,
                                     const std::filesystem::path& dir) {
  std::ostringstream out;
  std::istringstream hc(header_comment);
  std::string line;
  while (std::getline(hc, line)) out << "# " << line << '\n';
  out << "\n[campaign]\nname = " << sug_toml_string(t.name)
      << "\naircraft = " << sug_toml_string(sug_path(t.aircraft, dir))
      << "\ndatabase = " << sug_toml_string(sug_path(t.database, dir)) << '\n';
  if (!t.work_dir.empty())
    out << "work_dir = " << sug_toml_string(sug_path(t.work_dir, dir)) << '\n';
  out << "\n[mesh]\nlevel = " << sug_toml_string(t.mesh_level)
      << "\nfile = " << sug_toml_string(sug_path(t.mesh_file, dir))
      << "\naxes = " << sug_toml_string(t.mesh_axes)
      << "\nscale = " << fmt::format("{}", t.mesh_scale) << '\n';
  if (t.extrude_2d_thickness) {
    out << "extrude_2d_thickness = " << fmt::format("{}", *t.extrude_2d_thickness) << '\n';
  }
  out << "markers = {";
  for (std::size_t i = 0; i < t.markers.size(); ++i) {
    out << (i == 0 ? " " : ", ") << sug_toml_string(t.markers[i].first) << " = "
        << sug_toml_string(t.markers[i].second);
  }
  out << (t.markers.empty() ? "}" : " }") << '\n';
  out << "\n[[configurations]]\nname = " << sug_toml_string(t.configuration)
      << "\nloadout = " << sug_toml_string(t.loadout) << '\n';
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SuggestedCase& c = cases[i];
    out << fmt::format("\n# case {} of {}: score {:.6g}\n", i + 1, cases.size(), c.score)
        << "[[sweeps]]\nkind = \"static\"\nmach = " << sug_number(c.mach)
        << "\nalpha_deg = " << sug_number(c.alpha_rad / units::deg)
        << "\nbeta_deg = " << sug_number(c.beta_rad / units::deg)
        << "\naltitude_m = " << sug_number(t.altitude_m) << '\n';
  }
  return out.str();
}

}  // namespace vft::surrogate
