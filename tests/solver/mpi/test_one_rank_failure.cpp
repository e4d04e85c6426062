// A failure that is one rank's own is every rank's answer. The ILU(0) preconditioner is block
// Jacobi, each rank factoring its own rows: a singular pivot block on the last rank only (a real
// BlockIlu0 factoring a matrix with a rank-4 diagonal block there) must reach every rank, or the
// ranks that factored cleanly wait for ever in their next collective while the failing one has
// left the iteration (what the two-tank fighter at M 0.8 did, rank 0 spinning in MPI_Allreduce
// for an hour). Run at 1 and 2 ranks: at 1 the single rank is the failing one.
#include <gtest/gtest.h>
#include <mpi.h>

#include <vector>

#include "solver/linalg/block_sparse_matrix.hpp"
#include "solver/linalg/ilu0.hpp"
#include "solver/steady/parallel_context.hpp"

namespace vft::solver {
namespace {

using Edge = std::array<LocalIndex, 2>;

// Four rows in a chain, identity diagonal blocks; `singular` zeroes a row of block 2.
BlockSparseMatrix chain(bool singular) {
  BlockSparseMatrix a(4, 4, std::vector<Edge>{{0, 1}, {1, 2}, {2, 3}});
  for (LocalIndex r = 0; r < 4; ++r) a.add_to_diagonal(r, 1.0);
  if (singular) a.diagonal(2).row(3).setZero();
  return a;
}

TEST(OneRankFailure, SingularPivotOnTheLastRankIsKnownToEveryRank) {
  ParallelContext parallel;
  parallel.comm = MPI_COMM_WORLD;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const BlockSparseMatrix a = chain(rank == size - 1);
  BlockIlu0 ilu;
  const bool failed = parallel.any_rank_throws<SingularPivotError>([&] { ilu.factor(a); });
  EXPECT_TRUE(failed) << "rank " << rank;
  EXPECT_EQ(ilu.factored(), rank != size - 1);  // only the failing rank's factor is unusable

  // And the ranks are still in step: one more collective completes on all of them.
  EXPECT_EQ(parallel.sum(1.0), static_cast<double>(size));
}

TEST(OneRankFailure, NoRankFailingIsFalseEverywhere) {
  ParallelContext parallel;
  parallel.comm = MPI_COMM_WORLD;
  const BlockSparseMatrix a = chain(false);
  BlockIlu0 ilu;
  EXPECT_FALSE(parallel.any_rank_throws<SingularPivotError>([&] { ilu.factor(a); }));
  EXPECT_TRUE(ilu.factored());
}

TEST(OneRankFailure, OtherExceptionsAreNotSwallowed) {
  // Only the named failure is agreed; anything else (a programming error) still throws, on the
  // ranks where it happens (here all of them, so no rank is left in a collective).
  ParallelContext parallel;
  parallel.comm = MPI_COMM_WORLD;
  EXPECT_THROW((void)parallel.any_rank_throws<SingularPivotError>(
                   [] { throw std::logic_error("not a pivot"); }),
               std::logic_error);
}

}  // namespace
}  // namespace vft::solver
