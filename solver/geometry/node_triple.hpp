// Three node indices as a hashable key: the sorted nodes of a triangle, to pair the faces that
// two cells (or a cell and a boundary triangle) share.
#pragma once

#include <array>
#include <cstddef>
#include <functional>

#include "solver/mesh/mesh.hpp"

namespace vft::solver::geometry {

using NodeTriple = std::array<NodeIndex, 3>;

struct NodeTripleHash {
  std::size_t operator()(const NodeTriple& t) const noexcept {
    std::size_t h = std::hash<NodeIndex>{}(t[0]);
    h = h * 1000003U ^ std::hash<NodeIndex>{}(t[1]);
    return h * 1000003U ^ std::hash<NodeIndex>{}(t[2]);
  }
};

}  // namespace vft::solver::geometry
