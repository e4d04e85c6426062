#include "surrogate/daveml_export.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "db/export.hpp"

namespace vft::surrogate {

namespace {

std::string number(double v) { return fmt::format("{:.17g}", v); }

std::string units_of(AeroVariable v) { return file_scale(v) == 1.0 ? "nd" : "deg"; }

std::vector<double> refined(const std::vector<double>& bp, int refine) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    for (int k = 0; k < refine; ++k) out.push_back(bp[i] + (bp[i + 1] - bp[i]) * k / refine);
  }
  out.push_back(bp.back());
  return out;
}

}  // namespace

void write_daveml(const std::filesystem::path& path, const SurrogateAeroModel& m,
                  const DavemlExportOptions& options) {
  const SurrogateModel& model = m.model();
  if (options.refine < 1) throw std::invalid_argument("DAVE-ML export: refine must be >= 1");
  // Grid of each axis in SI, and its file-unit breakpoints.
  std::vector<std::vector<double>> grid;
  for (const Axis& a : model.axes()) grid.push_back(refined(a.basis.breakpoints(), options.refine));
  std::set<AeroVariable> inputs;
  for (const Axis& a : model.axes()) inputs.insert(a.variable);
  for (const Term& t : model.terms()) {
    if (t.multiplier) inputs.insert(*t.multiplier);
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
      << "  <fileHeader name=\"" << db::xml_escape(m.name()) << "\">\n"
      << "    <author name=\"vft surrogate export\" org=\"vft\"/>\n"
      << "    <description>"
      << db::xml_escape(fmt::format("vft surrogate model (source: {} {}, sha256 {}); tables of "
                                    "the cubic B-spline terms on their breakpoints refined {} "
                                    "times, linear interpolation (a term without axes: a "
                                    "constant's initialValue); body-axis coefficients about "
                                    "the model's moment reference",
                                    m.source().kind, m.source().description, m.source().sha256,
                                    options.refine))
      << "</description>\n  </fileHeader>\n";
  for (AeroVariable v : inputs) {
    out << "  <variableDef name=\"" << file_name(v) << "\" varID=\"" << file_name(v)
        << "\" units=\"" << units_of(v) << "\">\n    <isInput/>\n  </variableDef>\n";
  }
  for (std::size_t t = 0; t < model.terms().size(); ++t) {
    out << "  <variableDef name=\"term" << t << "\" varID=\"term" << t << "\" units=\"nd\"";
    // A term without axes is a constant: DAVE-ML's initialValue, no table.
    if (model.terms()[t].axes.empty()) {
      out << " initialValue=\"" << number(model.terms()[t].coefficients.at(0)) << "\"";
    }
    out << "/>\n";
  }
  // Outputs: sums of the terms times their multipliers (in file units: per degree of a
  // deflection is per radian times the degree).
  for (int c = 0; c < kCoefficientCount; ++c) {
    std::vector<std::string> parts;
    for (std::size_t t = 0; t < model.terms().size(); ++t) {
      const Term& term = model.terms()[t];
      if (term.coefficient != c) continue;
      if (!term.multiplier) {
        parts.push_back(fmt::format("<ci>term{}</ci>", t));
      } else {
        parts.push_back(fmt::format("<apply><times/><cn>{}</cn><ci>{}</ci><ci>term{}</ci></apply>",
                                    number(1.0 / file_scale(*term.multiplier)),
                                    file_name(*term.multiplier), t));
      }
    }
    if (parts.empty()) parts.push_back("<cn>0</cn>");
    if (parts.size() == 1) parts.push_back("<cn>0</cn>");
    out << "  <variableDef name=\"" << coefficient_name(c) << "\" varID=\"" << coefficient_name(c)
        << "\" units=\"nd\">\n    <calculation><math><apply><plus/>";
    for (const auto& p : parts) out << p;
    out << "</apply></math></calculation>\n    <isOutput/>\n  </variableDef>\n";
  }
  for (std::size_t a = 0; a < model.axes().size(); ++a) {
    const AeroVariable v = model.axes()[a].variable;
    out << "  <breakpointDef name=\"axis" << a << "\" bpID=\"axis" << a << "_bp\" units=\""
        << units_of(v) << "\">\n    <bpVals>";
    for (std::size_t i = 0; i < grid[a].size(); ++i) {
      out << (i == 0 ? "" : ", ") << number(grid[a][i] * file_scale(v));
    }
    out << "</bpVals>\n  </breakpointDef>\n";
  }
  for (std::size_t t = 0; t < model.terms().size(); ++t) {
    const Term& term = model.terms()[t];
    if (term.axes.empty()) continue;  // a constant (its variableDef's initialValue)
    out << "  <function name=\"term" << t << "_fn\">\n";
    for (int a : term.axes) {
      const auto& ax = model.axes()[static_cast<std::size_t>(a)];
      const double s = file_scale(ax.variable);
      out << "    <independentVarRef varID=\"" << file_name(ax.variable) << "\" min=\""
          << number(ax.basis.lower() * s) << "\" max=\"" << number(ax.basis.upper() * s)
          << "\" extrapolate=\"neither\"/>\n";
    }
    out << "    <dependentVarRef varID=\"term" << t << "\"/>\n"
        << "    <functionDefn name=\"term" << t << "_defn\">\n"
        << "      <griddedTableDef name=\"term" << t << "_table\" gtID=\"term" << t
        << "_table\">\n        <breakpointRefs>\n";
    for (int a : term.axes) out << "          <bpRef bpID=\"axis" << a << "_bp\"/>\n";
    out << "        </breakpointRefs>\n        <dataTable>";
    // Nodes in row-major order over the term's axes (the last fastest), as DAVE-ML wants.
    std::size_t nodes = 1;
    for (int a : term.axes) nodes *= grid[static_cast<std::size_t>(a)].size();
    const std::size_t last = grid[static_cast<std::size_t>(term.axes.back())].size();
    for (std::size_t k = 0; k < nodes; ++k) {
      AeroInput in;
      std::size_t rem = k;
      for (std::size_t j = term.axes.size(); j-- > 0;) {
        const auto& g = grid[static_cast<std::size_t>(term.axes[j])];
        set(in, model.axes()[static_cast<std::size_t>(term.axes[j])].variable, g[rem % g.size()]);
        rem /= g.size();
      }
      out << (k == 0 ? "" : (k % last == 0 ? ",\n          " : ", "))
          << number(model.term_value(t, in));
    }
    out << "</dataTable>\n      </griddedTableDef>\n    </functionDefn>\n  </function>\n";
  }
  // Check cases at grid nodes spread over the axes (a different node of each axis per shot),
  // with rates and deflections that are multipliers only at arbitrary values.
  if (options.check_points > 0) {
    out << "  <checkData>\n";
    for (std::size_t s = 0; s < options.check_points; ++s) {
      AeroInput in;
      std::map<AeroVariable, double> at;
      for (std::size_t a = 0; a < model.axes().size(); ++a) {
        const auto& g = grid[a];
        const std::size_t idx = (s * (2 * a + 3) + a) % g.size();
        at[model.axes()[a].variable] = g[idx];
      }
      for (AeroVariable v : inputs) {
        if (at.count(v) == 0) {
          // A multiplier-only input: a rate (|value| <= 0.1) or a deflection (<= 20 deg).
          const double base = file_scale(v) == 1.0 ? 0.1 : 0.35;
          at[v] = base * std::sin(1.7 * static_cast<double>(s) + static_cast<double>(v));
        }
      }
      for (const auto& [v, x] : at) set(in, v, x);
      const auto c = model.evaluate(in);
      out << "    <staticShot name=\"shot " << s << "\">\n      <checkInputs>\n";
      for (const auto& [v, x] : at) {
        out << "        <signal><signalName>" << file_name(v) << "</signalName><signalUnits>"
            << units_of(v) << "</signalUnits><signalValue>" << number(x * file_scale(v))
            << "</signalValue></signal>\n";
      }
      out << "      </checkInputs>\n      <checkOutputs>\n";
      for (int k = 0; k < kCoefficientCount; ++k) {
        out << "        <signal><signalName>" << coefficient_name(k)
            << "</signalName><signalUnits>nd</signalUnits><signalValue>"
            << number(c[static_cast<std::size_t>(k)]) << "</signalValue><tol>"
            << number(options.check_tolerance) << "</tol></signal>\n";
      }
      out << "      </checkOutputs>\n    </staticShot>\n";
    }
    out << "  </checkData>\n";
  }
  out << "</DAVEfunc>\n";
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream f(tmp);
    f << out.str();
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace vft::surrogate
