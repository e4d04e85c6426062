// Partitioning, distribution and halo exchange at any rank count (CTest runs 1 and 2): every
// node is owned once, the distributed dual mesh adds up to the serial one, the halo exchange
// fills every halo node from its owner, and a one-rank run is the serial mesh node for node.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "solver/dual/build_dual_mesh.hpp"
#include "solver/dual/closure.hpp"
#include "solver/mesh/box_mesh.hpp"
#include "solver/parallel/distribute.hpp"
#include "solver/parallel/halo_exchange.hpp"
#include "solver/parallel/partition.hpp"
#include "solver/parallel/reductions.hpp"
#include "tests/support/tolerance.hpp"

namespace vft::solver {
namespace {

using vft::testing::Tolerance;

int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

int size_of(MPI_Comm comm) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  return size;
}

// Every rank can make the same mesh; distribute_mesh reads it on the root only, so the others
// pass an empty one.
Mesh mixed_box() {
  BoxMeshOptions options;
  options.cells = {6, 5, 4};
  options.lower = {-1.0, 0.0, 0.5};
  options.upper = {2.0, 1.0, 2.5};
  options.kind = BoxCells::mixed;
  options.jitter = 0.3;
  options.seed = 11;
  return make_box_mesh(options);
}

Mesh mixed_rectangle() {
  RectangleMeshOptions options;
  options.cells = {9, 7};
  options.kind = RectangleCells::mixed;
  options.jitter = 0.3;
  return make_rectangle_mesh(options);
}

LocalMesh distribute_from(const Mesh& global, int root) {
  return distribute_mesh(rank_of(MPI_COMM_WORLD) == root ? global : Mesh{}, MPI_COMM_WORLD, root);
}

double norm(const Vector3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

TEST(Partition, OneLooksLikeAllZerosAndManyAreDeterministicAndBalanced) {
  const Mesh mesh = mixed_box();
  EXPECT_EQ(partition_nodes(mesh, 1), std::vector<int>(mesh.node_count(), 0));
  for (const int parts : {2, 3, 5}) {
    const std::vector<int> first = partition_nodes(mesh, parts);
    EXPECT_EQ(partition_nodes(mesh, parts), first) << parts << " parts";
    std::vector<std::size_t> sizes(static_cast<std::size_t>(parts), 0);
    for (const int p : first) {
      ASSERT_GE(p, 0);
      ASSERT_LT(p, parts);
      ++sizes[static_cast<std::size_t>(p)];
    }
    // METIS's default imbalance tolerance is 3 %; allow one node more for rounding.
    const double even = static_cast<double>(mesh.node_count()) / parts;
    for (const std::size_t s : sizes) {
      EXPECT_GT(s, 0U);
      EXPECT_LE(static_cast<double>(s), 1.03 * even + 1.0) << parts << " parts";
    }
  }
  // Every rank, partitioning on its own, gets rank 0's parts.
  std::vector<int> mine = partition_nodes(mesh, 2);
  std::vector<int> roots = mine;
  MPI_Bcast(roots.data(), static_cast<int>(roots.size()), MPI_INT, 0, MPI_COMM_WORLD);
  EXPECT_EQ(mine, roots);
}

TEST(Partition, RejectsImpossiblePartCounts) {
  const Mesh mesh = mixed_rectangle();
  EXPECT_THROW((void)partition_nodes(mesh, 0), std::invalid_argument);
  EXPECT_THROW((void)partition_nodes(mesh, static_cast<int>(mesh.node_count()) + 1),
               std::invalid_argument);
}

class DistributedMesh : public ::testing::TestWithParam<int> {};  // the root rank, 0 or the last

TEST_P(DistributedMesh, EveryNodeIsOwnedOnceAndTheDualAddsUpToTheSerialOne) {
  const int size = size_of(MPI_COMM_WORLD);
  const int root = GetParam() == 0 ? 0 : size - 1;
  for (const Mesh& global : {mixed_box(), mixed_rectangle()}) {
    const LocalMesh local = distribute_from(global, root);
    const std::size_t n = global.node_count();
    const std::string label = global.dimension == 3 ? "box" : "rectangle";

    // Ownership: once each, owned then halo, each increasing; coordinates follow the ids.
    std::vector<int> owners(n, 0);
    const auto owned = static_cast<std::size_t>(local.owned_count);
    for (std::size_t l = 0; l < owned; ++l) ++owners[static_cast<std::size_t>(local.global_ids[l])];
    MPI_Allreduce(MPI_IN_PLACE, owners.data(), static_cast<int>(n), MPI_INT, MPI_SUM,
                  MPI_COMM_WORLD);
    EXPECT_EQ(owners, std::vector<int>(n, 1)) << label;
    ASSERT_EQ(local.global_ids.size(), local.mesh.node_count());
    EXPECT_TRUE(
        std::is_sorted(local.global_ids.begin(), local.global_ids.begin() + local.owned_count));
    EXPECT_TRUE(
        std::is_sorted(local.global_ids.begin() + local.owned_count, local.global_ids.end()));
    for (std::size_t l = 0; l < local.global_ids.size(); ++l) {
      EXPECT_EQ(local.mesh.nodes[l], global.nodes[static_cast<std::size_t>(local.global_ids[l])]);
    }
    // The same markers, in the same order, on every rank.
    ASSERT_EQ(local.mesh.markers.size(), global.markers.size());
    for (std::size_t m = 0; m < global.markers.size(); ++m) {
      EXPECT_EQ(local.mesh.markers[m].name, global.markers[m].name);
    }
    EXPECT_EQ(local.mesh.dimension, global.dimension);

    const DualMesh serial = build_dual_mesh(global);
    const DualMesh dual = build_dual_mesh(local.mesh, local.owned_count, local.global_ids);
    EXPECT_LT(check_closure(dual).max_relative_error, 1e-12) << label;  // round-off only

    // Volumes: each owned node's equals its serial one (its cells are all here, in the same
    // order), so the totals agree to the round-off of the two summations.
    double volume = 0;
    for (std::size_t l = 0; l < owned; ++l) {
      const auto g = static_cast<std::size_t>(local.global_ids[l]);
      EXPECT_CLOSE(dual.volumes[l], serial.volumes[g], (Tolerance{1e-14, 0}));
      volume += dual.volumes[l];
    }
    double serial_volume = 0;
    for (const double v : serial.volumes) serial_volume += v;
    EXPECT_CLOSE(global_sum(volume, MPI_COMM_WORLD), serial_volume, (Tolerance{1e-12, 0}));

    // Edges: one with both ends owned here counts once, one shared with a neighbour half on each
    // side; together they are the serial edges.
    double edges = 0;
    for (const auto& [i, j] : dual.edges) edges += j < local.owned_count ? 1.0 : 0.5;
    EXPECT_EQ(global_sum(edges, MPI_COMM_WORLD), static_cast<double>(serial.edge_count()));

    // Boundary: per marker the node normals add up to the serial sum, and the faces kept for
    // output are the marker's faces, once over all ranks (total area equal).
    for (std::size_t m = 0; m < serial.boundaries.size(); ++m) {
      std::vector<double> sums(4, 0.0);  // normal sum (3), kept face count
      for (const Vector3& v : dual.boundaries[m].normals) {
        for (int d = 0; d < 3; ++d) sums[d] += v[d];
      }
      sums[3] = static_cast<double>(dual.boundaries[m].faces.face_count());
      global_sum(sums, MPI_COMM_WORLD);
      Vector3 expected{0, 0, 0};
      for (const Vector3& v : serial.boundaries[m].normals) {
        for (int d = 0; d < 3; ++d) expected[d] += v[d];
      }
      for (int d = 0; d < 3; ++d) {
        EXPECT_CLOSE(sums[d], expected[d], (Tolerance{1e-12, 1e-14})) << label << " marker " << m;
      }
      EXPECT_EQ(sums[3], static_cast<double>(global.markers[m].face_count()));
      double area = 0;
      double serial_area = 0;
      for (const Vector3& v : dual.boundaries[m].normals) area += norm(v);
      for (const Vector3& v : serial.boundaries[m].normals) serial_area += norm(v);
      EXPECT_CLOSE(global_sum(area, MPI_COMM_WORLD), serial_area, (Tolerance{1e-12, 0}));
    }

    // Halo exchange: halo entries start as -1 and must come back as their own global ids
    // (width 1), and as their coordinates (width 3, node-major).
    HaloExchange halo(MPI_COMM_WORLD, local.halo);
    std::vector<double> ids(local.global_ids.size(), -1.0);
    for (std::size_t l = 0; l < owned; ++l) ids[l] = static_cast<double>(local.global_ids[l]);
    halo.exchange(ids, 1);
    for (std::size_t l = 0; l < ids.size(); ++l) {
      EXPECT_EQ(ids[l], static_cast<double>(local.global_ids[l])) << label << " node " << l;
    }
    std::vector<double> xyz(3 * ids.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t l = 0; l < owned; ++l) {
      for (std::size_t d = 0; d < 3; ++d) xyz[3 * l + d] = local.mesh.nodes[l][d];
    }
    halo.start(xyz, 3);
    halo.finish();
    for (std::size_t l = 0; l < ids.size(); ++l) {
      for (std::size_t d = 0; d < 3; ++d) EXPECT_EQ(xyz[3 * l + d], local.mesh.nodes[l][d]);
    }
    // One rank has no neighbours; on more, a connected mesh gives every rank one.
    EXPECT_EQ(local.halo.ranks.empty(), size == 1) << label;
  }
}

INSTANTIATE_TEST_SUITE_P(Roots, DistributedMesh, ::testing::Values(0, 1),
                         [](const auto& test) { return test.param == 0 ? "first" : "last"; });

// One rank: the local mesh is the global one, so the dual is the serial dual bit for bit.
TEST(DistributedOneRank, IsTheSerialMesh) {
  if (size_of(MPI_COMM_WORLD) != 1) GTEST_SKIP() << "a one-rank property";
  const Mesh global = mixed_box();
  const LocalMesh local = distribute_mesh(global, MPI_COMM_WORLD);
  EXPECT_EQ(local.owned_count, static_cast<LocalIndex>(global.node_count()));
  EXPECT_EQ(local.mesh.nodes, global.nodes);
  EXPECT_EQ(local.mesh.cell_types, global.cell_types);
  EXPECT_EQ(local.mesh.cell_offsets, global.cell_offsets);
  EXPECT_EQ(local.mesh.cell_nodes, global.cell_nodes);
  ASSERT_EQ(local.mesh.markers.size(), global.markers.size());
  for (std::size_t m = 0; m < global.markers.size(); ++m) {
    EXPECT_EQ(local.mesh.markers[m].face_nodes, global.markers[m].face_nodes);
    EXPECT_EQ(local.mesh.markers[m].face_types, global.markers[m].face_types);
  }
  const DualMesh a = build_dual_mesh(global);
  const DualMesh b = build_dual_mesh(local.mesh, local.owned_count, local.global_ids);
  EXPECT_EQ(a.volumes, b.volumes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.edge_normals, b.edge_normals);
}

// An error found on the root reaches every rank instead of leaving them waiting for a part.
TEST(DistributedErrors, ARootErrorIsThrownOnEveryRank) {
  Mesh global = mixed_box();
  global.source = "broken.su2";
  const std::array<NodeIndex, 3> face{0, 1, static_cast<NodeIndex>(global.node_count())};
  global.markers[1].add_face(FaceType::triangle, face);
  try {
    (void)distribute_from(global, 0);
    ADD_FAILURE() << "no error";
  } catch (const std::exception& error) {
    EXPECT_THAT(error.what(), ::testing::AllOf(::testing::HasSubstr("broken.su2"),
                                               ::testing::HasSubstr("markers.xmax.faces"),
                                               ::testing::HasSubstr("out of range")));
  }
}

TEST(Reductions, SumMaxAndVectorSumOverRanks) {
  const int rank = rank_of(MPI_COMM_WORLD);
  const int size = size_of(MPI_COMM_WORLD);
  EXPECT_EQ(global_sum(rank + 1.0, MPI_COMM_WORLD), size * (size + 1) / 2.0);
  EXPECT_EQ(global_sum(std::int64_t{rank} + 1, MPI_COMM_WORLD),
            std::int64_t{size} * (size + 1) / 2);
  EXPECT_EQ(global_max(static_cast<double>(rank), MPI_COMM_WORLD), size - 1.0);
  EXPECT_EQ(global_min(static_cast<double>(rank), MPI_COMM_WORLD), 0.0);
  std::vector<double> values{1.0, static_cast<double>(rank)};
  global_sum(values, MPI_COMM_WORLD);
  EXPECT_EQ(values[0], static_cast<double>(size));
  EXPECT_EQ(values[1], size * (size - 1) / 2.0);
}

TEST(HaloExchangeErrors, BadArgumentsAreRejectedBeforeAnyMessage) {
  HaloPattern pattern{{0}, {{0}}, {{3}}};  // a self-exchange of node 0 into node 3
  HaloExchange halo(MPI_COMM_SELF, pattern);
  std::vector<double> values(4, 0.0);
  EXPECT_THROW(halo.start(values, 0), std::invalid_argument);
  EXPECT_THROW(halo.start(std::span<double>(values).first(3), 1), std::invalid_argument);
  EXPECT_THROW(halo.finish(), std::logic_error);
  values[0] = 2.5;
  halo.start(values, 1);
  EXPECT_THROW(halo.start(values, 1), std::logic_error);
  halo.finish();
  EXPECT_EQ(values[3], 2.5);
  const HaloPattern unmatched{{0}, {}, {}};  // one neighbour, no lists
  EXPECT_THROW(HaloExchange(MPI_COMM_SELF, unmatched), std::invalid_argument);
}

}  // namespace
}  // namespace vft::solver
