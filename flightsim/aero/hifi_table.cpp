#include "flightsim/aero/hifi_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "core/error.hpp"

namespace vft::flightsim {
namespace {

bool is_table_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// std::from_chars takes no leading '+', which the TP-1538 files use ("+5.0"); the whole token
// must be one finite number (no "1.0x", no "inf").
bool parse_table_number(std::string_view token, double& value) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '+' && token[1] != '-') {
    token.remove_prefix(1);
  }
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), last, value);
  return ec == std::errc{} && ptr == last && std::isfinite(value);
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 40;  // enough to recognise the token, short enough for one line
  if (token.size() <= kMax) return std::string(token);
  return std::string(token.substr(0, kMax)) + "...";
}

// Blend of two values that is exact at both ends (t = 0 gives lo, t = 1 gives hi), so that a
// table reproduces its file values at every node, the last one included.
double blend(double lo, double hi, double t) { return (1.0 - t) * lo + t * hi; }

}  // namespace

HifiAxis::HifiAxis(std::string name, std::vector<double> nodes)
    : name_(std::move(name)), nodes_(std::move(nodes)) {
  if (nodes_.size() < 2) {
    throw std::invalid_argument(fmt::format("axis {}: needs at least 2 nodes", name_));
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (!std::isfinite(nodes_[i])) {
      throw std::invalid_argument(fmt::format("axis {}: node {} is not finite", name_, i + 1));
    }
    if (i > 0 && !(nodes_[i] > nodes_[i - 1])) {
      throw std::invalid_argument(fmt::format("axis {}: node {} ({}) does not exceed node {} ({})",
                                              name_, i + 1, nodes_[i], i, nodes_[i - 1]));
    }
  }
}

AxisPosition HifiAxis::locate(double x) const {
  const std::size_t last_cell = nodes_.size() - 2;
  if (!(x > nodes_.front())) return {0, 0.0};  // below the table, or NaN: the first node
  if (!(x < nodes_.back())) return {last_cell, 1.0};
  // First node above x; x lies strictly inside the axis, so the cell below it exists.
  const auto above = std::upper_bound(nodes_.begin(), nodes_.end(), x);
  const auto i = static_cast<std::size_t>(std::distance(nodes_.begin(), above)) - 1;
  return {i, (x - nodes_[i]) / (nodes_[i + 1] - nodes_[i])};
}

HifiTable::HifiTable(std::string name, std::vector<std::size_t> shape, std::vector<double> values)
    : name_(std::move(name)), rank_(shape.size()), values_(std::move(values)) {
  if (rank_ < 1 || rank_ > shape_.size()) {
    throw std::invalid_argument(fmt::format("table {}: rank {} is not 1, 2 or 3", name_, rank_));
  }
  std::size_t count = 1;
  for (std::size_t d = 0; d < rank_; ++d) {
    if (shape[d] < 2) {
      throw std::invalid_argument(fmt::format("table {}: axis {} has < 2 nodes", name_, d + 1));
    }
    shape_[d] = shape[d];
    count *= shape[d];
  }
  if (values_.size() != count) {
    throw std::invalid_argument(
        fmt::format("table {}: {} values for a grid of {}", name_, values_.size(), count));
  }
}

double HifiTable::at(AxisPosition a) const {
  const double* p = values_.data() + a.index;
  return blend(p[0], p[1], a.fraction);
}

double HifiTable::at(AxisPosition a, AxisPosition b) const {
  const std::size_t n0 = shape_[0];
  const double* p = values_.data() + a.index + n0 * b.index;
  const double lo = blend(p[0], p[1], a.fraction);
  const double hi = blend(p[n0], p[n0 + 1], a.fraction);
  return blend(lo, hi, b.fraction);
}

double HifiTable::at(AxisPosition a, AxisPosition b, AxisPosition c) const {
  const std::size_t n0 = shape_[0];
  const std::size_t n01 = shape_[0] * shape_[1];
  const double* p = values_.data() + a.index + n0 * b.index + n01 * c.index;
  const double* q = p + n01;  // the same cell one node up the third axis
  const double lo =
      blend(blend(p[0], p[1], a.fraction), blend(p[n0], p[n0 + 1], a.fraction), b.fraction);
  const double hi =
      blend(blend(q[0], q[1], a.fraction), blend(q[n0], q[n0 + 1], a.fraction), b.fraction);
  return blend(lo, hi, c.fraction);
}

std::vector<double> read_hifi_numbers(const std::filesystem::path& file, std::size_t expected,
                                      const std::string& shape) {
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(
        {where, {}, {}, {}},
        fmt::format("cannot open the file: expected a TP-1538 table of {} numbers ({})", expected,
                    shape));
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) {
    throw InputError({where, {}, {}, {}}, "cannot read the file");
  }

  std::vector<double> values;
  values.reserve(expected);
  std::size_t found = 0;
  int line = 1;
  int column = 1;
  int last_line = 1;   // line of the last number: where a short file ends
  int extra_line = 0;  // where the first number beyond `expected` is, if any
  int extra_column = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    if (is_table_space(text[pos])) {
      if (text[pos] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
      ++pos;
      continue;
    }
    const std::size_t start = pos;
    const int token_column = column;
    while (pos < text.size() && !is_table_space(text[pos])) ++pos;
    column += static_cast<int>(pos - start);
    const std::string_view token(text.data() + start, pos - start);
    double value = 0;
    if (!parse_table_number(token, value)) {
      throw InputError({where, line, token_column, {}},
                       fmt::format("expected a finite number (value {} of {}, {}), got '{}'",
                                   found + 1, expected, shape, quoted(token)));
    }
    last_line = line;
    if (found < expected) {
      values.push_back(value);
    } else if (found == expected) {
      extra_line = line;
      extra_column = token_column;
    }
    ++found;
  }
  if (found < expected) {
    throw InputError({where, last_line, {}, {}},
                     fmt::format("expected {} numbers ({}), found {}", expected, shape, found));
  }
  if (found > expected) {
    throw InputError({where, extra_line, extra_column, {}},
                     fmt::format("expected {} numbers ({}), found {}: this is number {}", expected,
                                 shape, found, expected + 1));
  }
  return values;
}

HifiAxis read_hifi_axis(const std::filesystem::path& file, std::string name, std::size_t expected) {
  auto nodes = read_hifi_numbers(file, expected, fmt::format("{} breakpoints", name));
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (!(nodes[i] > nodes[i - 1])) {
      throw InputError({file.string(), {}, {}, {}},
                       fmt::format("{} breakpoints must increase strictly: value {} ({}) after {}",
                                   name, i + 1, nodes[i], nodes[i - 1]));
    }
  }
  return HifiAxis(std::move(name), std::move(nodes));
}

HifiTable read_hifi_table(const std::filesystem::path& file, std::string name,
                          std::initializer_list<const HifiAxis*> axes) {
  std::vector<std::size_t> shape;
  std::string names;
  std::string sizes;
  std::size_t count = 1;
  for (const HifiAxis* axis : axes) {
    names += (names.empty() ? "" : " x ") + axis->name();
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(axis->size());
    shape.push_back(axis->size());
    count *= axis->size();
  }
  auto values = read_hifi_numbers(file, count, fmt::format("{} on {} = {}", name, names, sizes));
  return HifiTable(std::move(name), std::move(shape), std::move(values));
}

}  // namespace vft::flightsim
