#include "db/export.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "core/error.hpp"

namespace vft::db {

namespace {

constexpr double kGridTolerance = 1e-6;  // Mach and degrees: far below any sensible grid step

double parse_double(const std::string& s, const std::string& what) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("{}: expected a number, got \"{}\"", what, s));
  }
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p - start));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

// The file writes through a temporary name, like every output of the database.
template <class Write>
void write_atomically(const std::filesystem::path& path, Write write) {
  auto tmp = path;
  tmp += fmt::format(".tmp-{}", ::getpid());
  {
    std::ofstream out(tmp, std::ios::trunc);
    write(out);
    out.close();
    if (!out) {
      std::filesystem::remove(tmp);
      throw std::runtime_error("error writing " + path.string());
    }
  }
  std::filesystem::rename(tmp, path);
}

std::string number(double v) { return fmt::format("{:.17g}", v); }

}  // namespace

std::vector<double> parse_grid_axis(const std::string& text, const std::string& what) {
  std::vector<double> v;
  const auto parts = split(text, ':');
  if (parts.size() == 3) {
    const double start = parse_double(parts[0], what);
    const double step = parse_double(parts[1], what);
    const double stop = parse_double(parts[2], what);
    if (step <= 0 || stop < start) {
      throw std::invalid_argument(
          fmt::format("{}: \"{}\" needs start <= stop and a positive step", what, text));
    }
    const double n = std::floor((stop - start) / step + 1e-9);
    if (n > 100000) throw std::invalid_argument(fmt::format("{}: too many points", what));
    for (int i = 0; i <= static_cast<int>(n); ++i) v.push_back(start + i * step);
  } else if (parts.size() == 1) {
    for (const auto& p : split(text, ',')) v.push_back(parse_double(p, what));
  } else {
    throw std::invalid_argument(fmt::format(
        "{}: expected a value, a list \"a,b,c\" or \"start:step:stop\", got \"{}\"", what, text));
  }
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] <= v[i - 1]) {
      throw std::invalid_argument(fmt::format("{}: breakpoints must increase: \"{}\"", what, text));
    }
  }
  return v;
}

GriddedData gridded_data(Database& db, const QueryFilter& selection, const ExportGrid& grid,
                         const std::vector<std::string>& coefficients) {
  QueryFilter f = selection;
  f.all_runs = false;
  f.status = RunStatus::ok;
  const auto span = [](const std::vector<double>& a) {
    return Range{a.front() - kGridTolerance, a.back() + kGridTolerance};
  };
  if (grid.mach.empty() || grid.alpha_deg.empty() || grid.beta_deg.empty()) {
    throw std::invalid_argument("export: every grid axis needs at least one breakpoint");
  }
  f.mach = span(grid.mach);
  f.alpha_deg = span(grid.alpha_deg);
  f.beta_deg = span(grid.beta_deg);
  const std::vector<ResultRow> rows = query_results(db, f);
  const std::string file = db.file().string();

  std::set<std::string> configurations;
  for (const auto& r : rows) {
    configurations.insert(fmt::format("{}/{} loadout '{}' deflections {}", r.aircraft,
                                      r.configuration, r.loadout,
                                      nlohmann::json(r.deflections_deg).dump()));
  }
  if (configurations.size() > 1) {
    std::string list;
    for (const auto& c : configurations) list += "\n  " + c;
    throw InputError({file, {}, {}, "configuration"},
                     fmt::format("the selection matches {} configurations; narrow it with "
                                 "--aircraft, --configuration, --loadout or --deflection:{}",
                                 configurations.size(), list));
  }
  for (const auto& c : coefficients) coefficient(Coefficients{}, c);  // unknown names throw

  const auto index_on = [](const std::vector<double>& axis, double x) -> int {
    for (std::size_t i = 0; i < axis.size(); ++i) {
      if (std::fabs(axis[i] - x) <= kGridTolerance) return static_cast<int>(i);
    }
    return -1;
  };
  const std::size_t na = grid.alpha_deg.size(), nb = grid.beta_deg.size();
  const std::size_t nodes = grid.mach.size() * nb * na;
  std::vector<const ResultRow*> at(nodes, nullptr);
  for (const auto& r : rows) {
    const int im = index_on(grid.mach, r.mach), ib = index_on(grid.beta_deg, r.beta_deg),
              ia = index_on(grid.alpha_deg, r.alpha_deg);
    if (im < 0 || ib < 0 || ia < 0 || !r.coefficients) continue;
    const std::size_t k = (static_cast<std::size_t>(im) * nb + static_cast<std::size_t>(ib)) * na +
                          static_cast<std::size_t>(ia);
    if (at[k] != nullptr) {
      throw InputError({file, {}, {}, "kind"},
                       fmt::format("two stored cases at Mach {}, alpha {} deg, beta {} deg ({} and "
                                   "{}); select one with --kind or a mesh-specific database",
                                   r.mach, r.alpha_deg, r.beta_deg, at[k]->case_key, r.case_key));
    }
    at[k] = &r;
  }
  GriddedData d;
  d.grid = grid;
  d.coefficients = coefficients;
  d.values.assign(coefficients.size(), std::vector<double>(nodes));
  for (std::size_t im = 0; im < grid.mach.size(); ++im) {
    for (std::size_t ib = 0; ib < nb; ++ib) {
      for (std::size_t ia = 0; ia < na; ++ia) {
        const std::size_t k = (im * nb + ib) * na + ia;
        if (at[k] == nullptr) {
          throw InputError({file, {}, {}, "grid"},
                           fmt::format("no stored ok result at Mach {}, alpha {} deg, beta {} deg "
                                       "for the selection: choose a grid of stored points",
                                       grid.mach[im], grid.alpha_deg[ia], grid.beta_deg[ib]));
        }
        for (std::size_t c = 0; c < coefficients.size(); ++c) {
          d.values[c][k] = coefficient(*at[k]->coefficients, coefficients[c]);
        }
      }
    }
  }
  const ResultRow& first = *at[0];
  d.description = fmt::format(
      "vft aero database {}: aircraft {}, configuration {}, loadout '{}', deflections {} (deg), "
      "component {}, current ok runs; moment reference [{}, {}, {}] m, S = {} m2, b = {} m, "
      "c = {} m",
      db.file().filename().string(), first.aircraft, first.configuration, first.loadout,
      nlohmann::json(first.deflections_deg).dump(), selection.component,
      first.reference->moment_reference_m.x(), first.reference->moment_reference_m.y(),
      first.reference->moment_reference_m.z(), first.reference->area_m2, first.reference->span_m,
      first.reference->chord_m);
  return d;
}

void write_gridded_csv(const std::filesystem::path& path, const GriddedData& d) {
  write_atomically(path, [&](std::ostream& out) {
    out << "# " << d.description << '\n';
    out << "mach,alpha_deg,beta_deg";
    for (const auto& c : d.coefficients) out << ',' << c;
    out << '\n';
    const std::size_t na = d.grid.alpha_deg.size(), nb = d.grid.beta_deg.size();
    for (std::size_t im = 0; im < d.grid.mach.size(); ++im) {
      for (std::size_t ib = 0; ib < nb; ++ib) {
        for (std::size_t ia = 0; ia < na; ++ia) {
          const std::size_t k = (im * nb + ib) * na + ia;
          out << number(d.grid.mach[im]) << ',' << number(d.grid.alpha_deg[ia]) << ','
              << number(d.grid.beta_deg[ib]);
          for (const auto& v : d.values) out << ',' << number(v[k]);
          out << '\n';
        }
      }
    }
  });
}

namespace {

struct Axis {
  const char* var_id;
  const char* units;
  const std::vector<double>* values;
};

}  // namespace

void write_gridded_daveml(const std::filesystem::path& path, const GriddedData& d,
                          std::size_t check_points, double check_tolerance) {
  // Table order mach, beta, alpha matches GriddedData's layout (alpha fastest).
  const std::vector<Axis> all = {{"mach", "nd", &d.grid.mach},
                                 {"beta", "deg", &d.grid.beta_deg},
                                 {"alpha", "deg", &d.grid.alpha_deg}};
  std::vector<Axis> axes;
  for (const auto& a : all) {
    if (a.values->size() > 1) axes.push_back(a);
  }
  if (axes.empty()) {
    throw std::invalid_argument(
        "DAVE-ML export: the grid has one point; give at least one axis two breakpoints");
  }
  const std::size_t na = d.grid.alpha_deg.size(), nb = d.grid.beta_deg.size();
  const std::size_t nodes = d.grid.mach.size() * nb * na;
  write_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
        << "  <fileHeader name=\"vft aero database export\">\n"
        << "    <author name=\"vft db export\" org=\"vft\"/>\n"
        << "    <creationDate date=\"" << utc_timestamp_now().substr(0, 10) << "\"/>\n"
        << "    <description>" << xml_escape(d.description) << "; grid Mach "
        << xml_escape(nlohmann::json(d.grid.mach).dump()) << ", alpha "
        << xml_escape(nlohmann::json(d.grid.alpha_deg).dump()) << " deg, beta "
        << xml_escape(nlohmann::json(d.grid.beta_deg).dump()) << " deg</description>\n"
        << "  </fileHeader>\n";
    for (const auto& a : axes) {
      out << "  <variableDef name=\"" << a.var_id << "\" varID=\"" << a.var_id << "\" units=\""
          << a.units << "\">\n    <isInput/>\n  </variableDef>\n";
    }
    for (const auto& c : d.coefficients) {
      out << "  <variableDef name=\"" << c << "\" varID=\"" << c
          << "\" units=\"nd\">\n    <isOutput/>\n  </variableDef>\n";
    }
    for (const auto& a : axes) {
      out << "  <breakpointDef name=\"" << a.var_id << "\" bpID=\"" << a.var_id << "_bp\" units=\""
          << a.units << "\">\n    <bpVals>";
      for (std::size_t i = 0; i < a.values->size(); ++i) {
        out << (i == 0 ? "" : ", ") << number((*a.values)[i]);
      }
      out << "</bpVals>\n  </breakpointDef>\n";
    }
    for (std::size_t c = 0; c < d.coefficients.size(); ++c) {
      const std::string& name = d.coefficients[c];
      out << "  <function name=\"" << name << "_fn\">\n";
      for (const auto& a : axes) {
        out << "    <independentVarRef varID=\"" << a.var_id << "\" min=\""
            << number(a.values->front()) << "\" max=\"" << number(a.values->back())
            << "\" extrapolate=\"neither\"/>\n";
      }
      out << "    <dependentVarRef varID=\"" << name << "\"/>\n"
          << "    <functionDefn name=\"" << name << "_defn\">\n"
          << "      <griddedTableDef name=\"" << name << "_table\" gtID=\"" << name << "_table\">\n"
          << "        <breakpointRefs>\n";
      for (const auto& a : axes) out << "          <bpRef bpID=\"" << a.var_id << "_bp\"/>\n";
      out << "        </breakpointRefs>\n        <dataTable>";
      for (std::size_t k = 0; k < nodes; ++k) {
        out << (k == 0 ? "" : (k % na == 0 ? ",\n          " : ", ")) << number(d.values[c][k]);
      }
      out << "</dataTable>\n      </griddedTableDef>\n    </functionDefn>\n  </function>\n";
    }
    // Check cases at stored points spread evenly over the nodes.
    const std::size_t shots = std::min(check_points, nodes);
    if (shots > 0) {
      out << "  <checkData>\n";
      for (std::size_t s = 0; s < shots; ++s) {
        const std::size_t k = shots == 1 ? 0 : s * (nodes - 1) / (shots - 1);
        const std::size_t ia = k % na, ib = (k / na) % nb, im = k / (na * nb);
        const double at[3] = {d.grid.mach[im], d.grid.beta_deg[ib], d.grid.alpha_deg[ia]};
        out << "    <staticShot name=\"stored point " << k << "\">\n      <checkInputs>\n";
        for (std::size_t ax = 0; ax < all.size(); ++ax) {
          if (all[ax].values->size() < 2) continue;
          out << "        <signal><signalName>" << all[ax].var_id << "</signalName><signalUnits>"
              << all[ax].units << "</signalUnits><signalValue>" << number(at[ax])
              << "</signalValue></signal>\n";
        }
        out << "      </checkInputs>\n      <checkOutputs>\n";
        for (std::size_t c = 0; c < d.coefficients.size(); ++c) {
          out << "        <signal><signalName>" << d.coefficients[c]
              << "</signalName><signalUnits>nd</signalUnits><signalValue>" << number(d.values[c][k])
              << "</signalValue><tol>" << number(check_tolerance) << "</tol></signal>\n";
        }
        out << "      </checkOutputs>\n    </staticShot>\n";
      }
      out << "  </checkData>\n";
    }
    out << "</DAVEfunc>\n";
  });
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (const char ch : s) {
    switch (ch) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += ch;
    }
  }
  return o;
}

}  // namespace vft::db
