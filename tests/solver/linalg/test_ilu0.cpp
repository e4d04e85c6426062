// Block ILU(0): exact where the pattern has no fill-in, equal to an independent dense
// elimination restricted to the pattern elsewhere (whose product L U reproduces A on the
// pattern, the defining property of ILU(0)), block Jacobi across ranks, reuse and bad pivots.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <stdexcept>
#include <string>

#include "solver/linalg/block_sparse_matrix.hpp"
#include "solver/linalg/ilu0.hpp"
#include "tests/solver/linalg/linalg_test_support.hpp"

namespace vft::solver {
namespace {

using Edge = std::array<LocalIndex, 2>;
using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd ilu_as_vector(const std::vector<double>& v) {
  return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> ilu_solve(const BlockIlu0& m, const std::vector<double>& rhs) {
  std::vector<double> z(rhs.size());
  m.solve(rhs, z);
  return z;
}

TEST(BlockIlu0, IsAnExactSolveForABlockTridiagonalMatrix) {
  // A chain: row i couples to i - 1 and i + 1 only, so Gaussian elimination makes no fill-in
  // and ILU(0) is the complete LU factorization.
  constexpr LocalIndex n = 40;
  std::vector<Edge> edges;
  for (LocalIndex i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1});
  BlockSparseMatrix a(n, n, edges);
  testing::fill_diagonally_dominant(a, {}, 1.05, 21);
  BlockIlu0 m;
  m.factor(a);
  const std::vector<double> b = testing::random_vector({}, n, 5);
  const std::vector<double> x = ilu_solve(m, b);
  std::vector<double> ax(b.size());
  a.multiply(x, ax);
  // Backward-stable LU of a well-conditioned (dominance 1.05 on a chain, condition number of
  // order 100) system: residual of order n * eps * ||A|| ||x||, far below 1e-12 relative.
  EXPECT_LE((ilu_as_vector(ax) - ilu_as_vector(b)).norm(), 1e-12 * ilu_as_vector(b).norm());
}

// Reference ILU(0): elimination on a dense array of blocks, every update outside the pattern
// discarded. Returns the dense product L U.
MatrixXd dense_ilu0_product(const BlockSparseMatrix& a) {
  const int n = a.row_count();
  const MatrixXd dense = testing::to_dense(a);
  std::vector<std::vector<Block>> f(static_cast<std::size_t>(n),
                                    std::vector<Block>(static_cast<std::size_t>(n)));
  std::vector<std::vector<bool>> in_pattern(static_cast<std::size_t>(n),
                                            std::vector<bool>(static_cast<std::size_t>(n), false));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      f[ui][uj] = dense.block<5, 5>(5 * i, 5 * j);
      in_pattern[ui][uj] = a.find_slot(i, j) >= 0;
    }
  }
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    const Block pivot_inverse = f[k][k].inverse();
    for (std::size_t i = k + 1; i < static_cast<std::size_t>(n); ++i) {
      if (!in_pattern[i][k]) continue;
      f[i][k] = f[i][k] * pivot_inverse;
      for (std::size_t j = k + 1; j < static_cast<std::size_t>(n); ++j) {
        if (in_pattern[i][j] && in_pattern[k][j]) f[i][j] -= f[i][k] * f[k][j];
      }
    }
  }
  MatrixXd lower = MatrixXd::Identity(5 * n, 5 * n);
  MatrixXd upper = MatrixXd::Zero(5 * n, 5 * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      if (!in_pattern[ui][uj]) continue;
      (j < i ? lower : upper).block<5, 5>(5 * i, 5 * j) = f[ui][uj];
    }
  }
  return lower * upper;
}

TEST(BlockIlu0, EqualsDenseEliminationRestrictedToTheSparsityPattern) {
  // 14 nodes, each pair coupled with probability 0.3: an irregular pattern with fill-in.
  constexpr LocalIndex n = 14;
  std::vector<Edge> edges;
  for (LocalIndex i = 0; i < n; ++i) {
    for (LocalIndex j = i + 1; j < n; ++j) {
      if (testing::unit_random(static_cast<std::uint64_t>(100 * i + j)) < 0.3)
        edges.push_back({i, j});
    }
  }
  BlockSparseMatrix a(n, n, edges);
  testing::fill_diagonally_dominant(a, {}, 1.1, 9);
  const MatrixXd lu = dense_ilu0_product(a);
  const MatrixXd dense = testing::to_dense(a);

  // The reference has the ILU(0) property: L U = A on every block of the pattern (up to the
  // round-off of the eliminations, entries of A are O(10)).
  for (LocalIndex i = 0; i < n; ++i) {
    for (LocalIndex j = 0; j < n; ++j) {
      if (a.find_slot(i, j) < 0) continue;
      EXPECT_LE((lu.block<5, 5>(5 * i, 5 * j) - dense.block<5, 5>(5 * i, 5 * j)).norm(), 1e-11)
          << "block (" << i << ", " << j << ")";
    }
  }

  BlockIlu0 m;
  m.factor(a);
  const std::vector<double> r = testing::random_vector({}, n, 17);
  const VectorXd z = ilu_as_vector(ilu_solve(m, r));
  const VectorXd reference = lu.partialPivLu().solve(ilu_as_vector(r));
  // Two factorizations of a well-conditioned matrix (dominance 1.1) in different operation
  // orders: they agree to a modest multiple of eps times the condition number.
  EXPECT_LE((z - reference).norm(), 1e-11 * reference.norm());
  // The pattern does fill in, so this is not the exact inverse: ILU(0) differs from LU here.
  const VectorXd exact = dense.partialPivLu().solve(ilu_as_vector(r));
  EXPECT_GT((z - exact).norm(), 1e-6 * exact.norm());
}

TEST(BlockIlu0, IgnoresHaloColumnsSoRanksGetBlockJacobi) {
  // 30 owned nodes and 18 halo nodes; the ILU(0) of the full matrix equals the ILU(0) of its
  // owned-by-owned part (same blocks, same operations in the same order: bitwise equal).
  const auto all_edges = testing::kuhn_grid_edges(4, 4, 3);
  std::vector<Edge> edges, owned_edges;
  for (const Edge& e : all_edges) {
    if (e[0] < 30) edges.push_back(e);
    if (e[1] < 30) owned_edges.push_back(e);
  }
  BlockSparseMatrix a(30, 48, edges);
  testing::fill_diagonally_dominant(a, {}, 1.1, 4);
  BlockSparseMatrix owned(30, 30, owned_edges);
  for (LocalIndex r = 0; r < 30; ++r) {
    for (LocalIndex c = 0; c < 30; ++c) {
      const auto slot = owned.find_slot(r, c);
      if (slot >= 0) owned.block(slot) = a.block(a.find_slot(r, c));
    }
  }
  ASSERT_LT(owned.block_count(), a.block_count());  // a does have halo blocks
  BlockIlu0 full_factor, owned_factor;
  full_factor.factor(a);
  owned_factor.factor(owned);
  const std::vector<double> r = testing::random_vector({}, 30, 8);
  EXPECT_EQ(ilu_solve(full_factor, r), ilu_solve(owned_factor, r));
}

TEST(BlockIlu0, RefactoringWithTheSamePatternMatchesAFreshFactor) {
  const auto edges = testing::kuhn_grid_edges(3, 3, 3);
  BlockSparseMatrix a(27, 27, edges);
  testing::fill_diagonally_dominant(a, {}, 1.1, 1);
  BlockIlu0 reused;
  reused.factor(a);
  testing::fill_diagonally_dominant(a, {}, 1.3, 2);  // new values, same pattern
  reused.factor(a);
  BlockIlu0 fresh;
  fresh.factor(a);
  const std::vector<double> r = testing::random_vector({}, 27, 3);
  EXPECT_EQ(ilu_solve(reused, r), ilu_solve(fresh, r));

  // And a different matrix of another size: the storage is set up anew.
  const BlockSparseMatrix small(2, 2, std::vector<Edge>{{0, 1}});
  BlockSparseMatrix b = small;
  testing::fill_diagonally_dominant(b, {}, 1.1, 6);
  reused.factor(b);
  EXPECT_EQ(reused.row_count(), 2);
  const std::vector<double> rb = testing::random_vector({}, 2, 3);
  const VectorXd zb = ilu_as_vector(ilu_solve(reused, rb));
  // Two nodes coupled both ways: no fill-in, ILU(0) = LU, so this is the exact solution.
  EXPECT_LE((testing::to_dense(b) * zb - ilu_as_vector(rb)).norm(),
            1e-13 * ilu_as_vector(rb).norm());
}

TEST(BlockIlu0, SingularPivotBlockIsReportedWithItsRow) {
  BlockSparseMatrix a(4, 4, std::vector<Edge>{{0, 1}, {2, 3}});
  for (LocalIndex r = 0; r < 4; ++r) a.add_to_diagonal(r, 1.0);
  a.diagonal(2).row(3).setZero();  // rank 4
  BlockIlu0 m;
  try {
    m.factor(a);
    ADD_FAILURE() << "no exception";
  } catch (const SingularPivotError& e) {
    EXPECT_NE(std::string(e.what()).find("pivot block of row 2 is singular"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(m.factored());
  std::vector<double> r(20), z(20);
  EXPECT_THROW(m.solve(r, z), std::logic_error);
}

TEST(BlockIlu0, SolveRejectsWrongSizes) {
  BlockSparseMatrix a(3, 5, std::vector<Edge>{{0, 1}, {1, 2}, {2, 3}});
  for (LocalIndex r = 0; r < 3; ++r) a.add_to_diagonal(r, 1.0);
  BlockIlu0 m;
  m.factor(a);
  std::vector<double> r(15), z_full(25), z_short(10), r_long(25);
  EXPECT_NO_THROW(m.solve(r, z_full));  // a full-length x is accepted
  EXPECT_THROW(m.solve(r, z_short), std::invalid_argument);
  EXPECT_THROW(m.solve(r_long, z_full), std::invalid_argument);
}

}  // namespace
}  // namespace vft::solver
