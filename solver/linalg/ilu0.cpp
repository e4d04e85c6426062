#include "solver/linalg/ilu0.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <limits>

namespace vft::solver {
namespace {

using IluIndex = std::size_t;

IluIndex at(std::int64_t i) { return static_cast<IluIndex>(i); }

}  // namespace

void BlockIlu0::set_up_pattern(const BlockSparseMatrix& a) {
  row_count_ = a.row_count();
  const auto rows = static_cast<IluIndex>(row_count_);
  const auto a_offsets = a.row_offsets();
  const auto a_columns = a.columns();
  source_offsets_.assign(a_offsets.begin(), a_offsets.end());
  offsets_.assign(rows + 1, 0);
  for (IluIndex r = 0; r < rows; ++r) {
    const auto begin = a_columns.begin() + a_offsets[r];
    const auto end = a_columns.begin() + a_offsets[r + 1];
    const auto owned = std::lower_bound(begin, end, row_count_) - begin;
    offsets_[r + 1] = offsets_[r] + owned;
  }
  columns_.resize(at(offsets_[rows]));
  diagonal_.resize(rows);
  for (IluIndex r = 0; r < rows; ++r) {
    const auto length = offsets_[r + 1] - offsets_[r];
    std::copy_n(a_columns.begin() + a_offsets[r], length, columns_.begin() + offsets_[r]);
    diagonal_[r] = offsets_[r] + (a.diagonal_slots()[r] - a_offsets[r]);
  }
  IluIndex longest = 0;
  for (IluIndex r = 0; r < rows; ++r)
    longest = std::max(longest, at(offsets_[r + 1] - offsets_[r]));
  work_row_.resize(longest);
  position_.assign(rows, -1);
  pattern_id_ = a.pattern_id();
}

void BlockIlu0::factor(const BlockSparseMatrix& a) {
  if (a.pattern_id() != pattern_id_) set_up_pattern(a);
  if (precision_ == IluPrecision::single_precision) {
    eliminate(a.values(), factors_single_, inverse_diagonal_single_);
  } else {
    eliminate(a.values(), factors_, inverse_diagonal_);
  }
}

template <class B>
void BlockIlu0::eliminate(std::span<const Block> values, std::vector<B>& factors,
                          std::vector<B>& inverse_diagonal) {
  using Scalar = typename B::Scalar;
  const auto rows = static_cast<IluIndex>(row_count_);
  factors.resize(columns_.size());
  inverse_diagonal.resize(rows);
  // Row by row (the IKJ form of Gaussian elimination): row i, copied to a double work row, is
  // reduced by the rows k < i it couples to, each update kept only where row i already has a
  // block (no fill-in); the finished row is stored in the factors' precision.
  for (IluIndex i = 0; i < rows; ++i) {
    const auto begin = offsets_[i];
    const auto length = at(offsets_[i + 1] - begin);
    const auto diagonal = at(diagonal_[i] - begin);
    Block* row = work_row_.data();
    std::copy_n(values.begin() + source_offsets_[i], length, row);
    for (IluIndex s = 0; s < length; ++s)
      position_[at(columns_[at(begin) + s])] = static_cast<std::int64_t>(s);
    for (IluIndex s = 0; s < diagonal; ++s) {
      const auto k = at(columns_[at(begin) + s]);
      const Block l = row[s] * inverse_diagonal[k].template cast<double>();
      row[s] = l;
      for (auto t = diagonal_[k] + 1; t < offsets_[k + 1]; ++t) {
        const auto p = position_[at(columns_[at(t)])];
        if (p >= 0) row[at(p)].noalias() -= l * factors[at(t)].template cast<double>();
      }
    }
    for (IluIndex s = 0; s < length; ++s) position_[at(columns_[at(begin) + s])] = -1;

    const Eigen::PartialPivLU<Block> lu(row[diagonal]);
    // A pivot block whose reciprocal condition is at round-off level leaves the solve no
    // significant digits; reject it rather than precondition with noise.
    const double rcond = lu.rcond();
    if (!(rcond > std::numeric_limits<double>::epsilon())) {
      pattern_id_ = 0;  // the factor is unusable
      throw SingularPivotError(
          fmt::format("block ILU(0): the pivot block of row {} is singular (reciprocal condition "
                      "number {:.3g})",
                      i, rcond));
    }
    inverse_diagonal[i] = lu.inverse().template cast<Scalar>();
    for (IluIndex s = 0; s < length; ++s) factors[at(begin) + s] = row[s].template cast<Scalar>();
  }
}

void BlockIlu0::solve(std::span<const double> rhs, std::span<double> x) const {
  const auto rows = static_cast<IluIndex>(row_count_);
  if (!factored()) throw std::logic_error("BlockIlu0::solve before a successful factor()");
  if (rhs.size() != rows * block_size || x.size() < rows * block_size) {
    throw std::invalid_argument(fmt::format(
        "BlockIlu0::solve: rhs has {} entries and x {}; expected {} and at least {} (5 per owned "
        "node)",
        rhs.size(), x.size(), rows * block_size, rows * block_size));
  }
  if (precision_ == IluPrecision::single_precision) {
    substitute(factors_single_, inverse_diagonal_single_, rhs, x.data());
  } else {
    substitute(factors_, inverse_diagonal_, rhs, x.data());
  }
}

template <class B>
void BlockIlu0::substitute(const std::vector<B>& factors, const std::vector<B>& inverse_diagonal,
                           std::span<const double> rhs, double* xs) const {
  const auto rows = static_cast<IluIndex>(row_count_);
  using Vector = BlockVector5;
  // Forward: L y = rhs (unit diagonal), y kept in x.
  for (IluIndex i = 0; i < rows; ++i) {
    Vector y = Eigen::Map<const Vector>(rhs.data() + block_size * i);
    for (auto s = offsets_[i]; s < diagonal_[i]; ++s) {
      y.noalias() -= factors[at(s)].template cast<double>() *
                     Eigen::Map<const Vector>(xs + block_size * at(columns_[at(s)]));
    }
    Eigen::Map<Vector>(xs + block_size * i) = y;
  }
  // Backward: U x = y.
  for (IluIndex i = rows; i-- > 0;) {
    Vector y = Eigen::Map<const Vector>(xs + block_size * i);
    for (auto s = diagonal_[i] + 1; s < offsets_[i + 1]; ++s) {
      y.noalias() -= factors[at(s)].template cast<double>() *
                     Eigen::Map<const Vector>(xs + block_size * at(columns_[at(s)]));
    }
    Eigen::Map<Vector>(xs + block_size * i).noalias() =
        inverse_diagonal[i].template cast<double>() * y;
  }
}

}  // namespace vft::solver
