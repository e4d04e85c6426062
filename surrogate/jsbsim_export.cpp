#include "surrogate/jsbsim_export.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/units.hpp"
#include "db/export.hpp"

namespace vft::surrogate {

namespace {

std::string jsb_number(double v) { return fmt::format("{:.17g}", v); }

std::vector<double> jsb_refined(const std::vector<double>& bp, int refine) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    for (int k = 0; k < refine; ++k) out.push_back(bp[i] + (bp[i + 1] - bp[i]) * k / refine);
  }
  out.push_back(bp.back());
  return out;
}

// JSBSim's axis names, CX..Cn.
constexpr const char* kJsbAxes[kCoefficientCount] = {"X", "Y", "Z", "ROLL", "PITCH", "YAW"};

// The multiplier's factors: a deflection or Mach is its property; a non-dimensional rate is
// b/2V (or cbar/2V) times the rate.
std::vector<std::string> jsb_multiplier(AeroVariable v) {
  switch (v) {
    case AeroVariable::p_hat:
      return {"aero/bi2vel", "velocities/p-aero-rad_sec"};
    case AeroVariable::q_hat:
      return {"aero/ci2vel", "velocities/q-aero-rad_sec"};
    case AeroVariable::r_hat:
      return {"aero/bi2vel", "velocities/r-aero-rad_sec"};
    case AeroVariable::alpha_dot_hat:
      return {"aero/ci2vel", "aero/alphadot-rad_sec"};
    default:
      return {jsbsim_property(v)};
  }
}

}  // namespace

std::string jsbsim_property(AeroVariable v) {
  switch (v) {
    case AeroVariable::alpha:
      return "aero/alpha-rad";
    case AeroVariable::beta:
      return "aero/beta-rad";
    case AeroVariable::mach:
      return "velocities/mach";
    case AeroVariable::elevator:
      return "fcs/elevator-pos-rad";
    case AeroVariable::aileron:
      return "fcs/left-aileron-pos-rad";
    case AeroVariable::rudder:
      return "fcs/rudder-pos-rad";
    case AeroVariable::trailing_edge_flap:
      return "fcs/flap-pos-rad";
    case AeroVariable::speedbrake:
      return "fcs/speedbrake-pos-rad";
    case AeroVariable::leading_edge_flap:
      return "fcs/lef-pos-rad";  // not one of JSBSim's own: the aircraft's FCS must write it
    default:
      throw std::invalid_argument(
          fmt::format("JSBSim export: no JSBSim property for {}", vft::to_string(v)));
  }
}

std::string jsbsim_aerodynamics(const SurrogateAeroModel& m, const JsbsimExportOptions& options) {
  const SurrogateModel& model = m.model();
  if (options.refine < 1) throw std::invalid_argument("JSBSim export: refine must be >= 1");
  std::vector<std::vector<double>> grid;
  for (const Axis& a : model.axes())
    grid.push_back(jsb_refined(a.basis.breakpoints(), options.refine));
  for (std::size_t t = 0; t < model.terms().size(); ++t) {
    if (model.terms()[t].axes.size() > 3) {
      throw std::invalid_argument(fmt::format(
          "JSBSim export: term {} ({}) has {} inputs; JSBSim tables take at most 3", t,
          coefficient_name(model.terms()[t].coefficient), model.terms()[t].axes.size()));
    }
  }
  const ReferenceGeometry r = m.reference();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- " << db::xml_escape(m.name()) << ": vft surrogate model (source: "
      << db::xml_escape(m.source().kind + " " + m.source().description)
      << "), exported by vft surrogate export --format jsbsim.\n"
      << "     Body-axis coefficients about the model's moment reference point (body axes, m): "
      << fmt::format("{:.6g} {:.6g} {:.6g}", r.moment_reference_m.x(), r.moment_reference_m.y(),
                     r.moment_reference_m.z())
      << ";\n     put the aircraft's AERORP there. Reference geometry for <metrics>: "
      << fmt::format("wingarea {:.6g} FT2, wingspan {:.6g} FT, chord {:.6g} FT.\n",
                     r.area_m2 / units::ft2, r.span_m / units::ft, r.chord_m / units::ft)
      << "     Tables: each term on its axes' breakpoints refined " << options.refine
      << " times (JSBSim interpolates linearly and clamps at the ends); a term without axes is\n   "
         "  a constant <value>. -->\n"
      << "<aerodynamics>\n";
  for (int c = 0; c < kCoefficientCount; ++c) {
    out << "  <axis name=\"" << kJsbAxes[c] << "\">\n";
    const char* length = c == 3 || c == 5 ? "metrics/bw-ft" : (c == 4 ? "metrics/cbarw-ft" : "");
    for (std::size_t t = 0; t < model.terms().size(); ++t) {
      const Term& term = model.terms()[t];
      if (term.coefficient != c) continue;
      // Built with fmt: GCC 12 at -O3 reports a false -Wrestrict in std::string's append here
      // (GCC bug 105329), which fails the Release (benchmark) build under -Werror.
      std::string what = fmt::format(
          "{}{} of", coefficient_name(c),
          term.multiplier ? fmt::format(" per {} (SI)", file_name(*term.multiplier)) : "");
      for (int a : term.axes) {
        what += fmt::format(" {}", file_name(model.axes()[static_cast<std::size_t>(a)].variable));
      }
      if (term.axes.empty()) what += " nothing (a constant)";
      out << "    <function name=\"aero/vft/" << coefficient_name(c) << "_term" << t << "\">\n"
          << "      <description>" << db::xml_escape(what) << "</description>\n"
          << "      <product>\n"
          << "        <property>aero/qbar-psf</property>\n"
          << "        <property>metrics/Sw-sqft</property>\n";
      if (*length != '\0') out << "        <property>" << length << "</property>\n";
      if (term.multiplier) {
        for (const std::string& p : jsb_multiplier(*term.multiplier)) {
          out << "        <property>" << p << "</property>\n";
        }
      }
      const std::size_t d = term.axes.size();
      if (d == 0) {
        // A term without axes is a constant: a <value> in the product instead of a table.
        out << "        <value>" << jsb_number(term.coefficients.at(0)) << "</value>\n"
            << "      </product>\n    </function>\n";
        continue;
      }
      out << "        <table>\n";
      static constexpr const char* kLookup[3] = {"row", "column", "table"};
      for (std::size_t k = 0; k < d; ++k) {
        out << "          <independentVar lookup=\"" << kLookup[k] << "\">"
            << jsbsim_property(model.axes()[static_cast<std::size_t>(term.axes[k])].variable)
            << "</independentVar>\n";
      }
      const auto& g0 = grid[static_cast<std::size_t>(term.axes[0])];
      const std::vector<double> one = {0.0};
      const auto& g1 = d >= 2 ? grid[static_cast<std::size_t>(term.axes[1])] : one;
      const auto& g2 = d >= 3 ? grid[static_cast<std::size_t>(term.axes[2])] : one;
      // Inputs off the term's axes at their lower ends (inside the box: no clamping warning).
      AeroInput base;
      for (const Axis& a : model.axes()) set(base, a.variable, a.basis.lower());
      for (double z : g2) {
        out << "          <tableData" << (d == 3 ? " breakPoint=\"" + jsb_number(z) + "\"" : "")
            << ">\n";
        if (d >= 2) {
          out << "           ";
          for (double y : g1) out << ' ' << jsb_number(y);
          out << '\n';
        }
        for (double x : g0) {
          out << "            " << jsb_number(x);
          for (double y : g1) {
            AeroInput in = base;
            set(in, model.axes()[static_cast<std::size_t>(term.axes[0])].variable, x);
            if (d >= 2) set(in, model.axes()[static_cast<std::size_t>(term.axes[1])].variable, y);
            if (d >= 3) set(in, model.axes()[static_cast<std::size_t>(term.axes[2])].variable, z);
            out << ' ' << jsb_number(model.term_value(t, in));
          }
          out << '\n';
        }
        out << "          </tableData>\n";
      }
      out << "        </table>\n      </product>\n    </function>\n";
    }
    out << "  </axis>\n";
  }
  out << "</aerodynamics>\n";
  return out.str();
}

void write_jsbsim(const std::filesystem::path& path, const SurrogateAeroModel& model,
                  const JsbsimExportOptions& options) {
  const std::string text = jsbsim_aerodynamics(model, options);
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace vft::surrogate
