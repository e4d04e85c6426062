#pragma once
// The median-dual control volumes of one rank's part of a mesh, as the edge-based finite-volume
// scheme uses them. Local node numbering: nodes [0, owned_count) are owned by this rank (their
// control volumes are complete and they carry unknowns); nodes [owned_count, node_count) are
// halo copies of neighbours' nodes, kept up to date by parallel/halo_exchange.
//
// An edge (i, j) is stored once, i < j, with the area-weighted normal of the dual face between
// the control volumes of i and j, pointing from i to j. Every edge touching an owned node is
// present (edges between two halo nodes are not). Boundary normals are per node and marker:
// the area-weighted outward normal of the node's share of the marker's faces (owned nodes only).
// Closure: for every owned node, the sum of its outgoing edge normals (sign flipped when the node
// is j) plus its boundary normals is zero to round-off (dual/closure.hpp checks it).
// In 2-D the normals lie in the xy-plane and "volumes" are areas (per unit depth).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/mesh/mesh.hpp"

namespace vft::solver {

using LocalIndex = std::int32_t;
using Vector3 = std::array<double, 3>;

struct DualBoundary {
  std::string name;               // the mesh marker
  std::vector<LocalIndex> nodes;  // owned nodes on the marker
  std::vector<Vector3> normals;   // outward, area-weighted, one per entry of nodes
  // First moments of those shares, the integral of x cross n dA over each (mesh coordinates):
  // with `normals` they give the exact flux of any rigid-body velocity field through the share
  // (solver/motion/rigid_motion.hpp), and they close per node like the normals.
  std::vector<Vector3> moments;
  // The marker's faces in local numbering, each face kept on exactly one rank (for surface
  // output and surface integrals): faces of compressed rows as in BoundaryMarker.
  BoundaryMarker faces;
};

struct DualMesh {
  int dimension = 3;
  LocalIndex owned_count = 0;
  std::vector<Point> coordinates;                // all local nodes (owned, then halo)
  std::vector<double> volumes;                   // all local nodes; exact for owned nodes
  std::vector<std::int64_t> global_ids;          // all local nodes
  std::vector<std::array<LocalIndex, 2>> edges;  // i < j
  std::vector<Vector3> edge_normals;             // one per edge, from i to j
  // One per edge: the integral of x cross n dA over the dual face (the sum over its planar
  // facets of centroid cross area normal, exact). For every owned node the signed sum over its
  // edges plus its boundary moments is zero to round-off, as for the normals: the closed surface
  // integral of x cross n vanishes. Rigid-body grid fluxes built from them satisfy the geometric
  // conservation law exactly.
  std::vector<Vector3> edge_moments;
  std::vector<DualBoundary> boundaries;  // one per mesh marker, same order as the mesh's

  [[nodiscard]] LocalIndex node_count() const noexcept {
    return static_cast<LocalIndex>(coordinates.size());
  }
  [[nodiscard]] std::size_t edge_count() const noexcept { return edges.size(); }
};

}  // namespace vft::solver
