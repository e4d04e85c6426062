#include "solver/parallel/distribute.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "solver/parallel/mpi_call.hpp"
#include "solver/parallel/partition.hpp"

namespace vft::solver {
namespace {

constexpr int kIntegersTag = 9101;
constexpr int kRealsTag = 9102;
constexpr int kBytesTag = 9103;

void check_distribute_mpi(int status, const char* call) {
  check_mpi_call(status, "distribute_mesh", call);
}

int message_count(std::size_t size) {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::runtime_error(
        fmt::format("distribute_mesh: a part of {} entries exceeds one MPI message", size));
  }
  return static_cast<int>(size);
}

// Node indices out of range would send garbage or crash the root; build_dual_mesh checks the
// rest of the mesh on each rank.
void check_node_indices(const Mesh& global) {
  const auto n = static_cast<NodeIndex>(global.node_count());
  for (std::size_t c = 0; c < global.cell_count(); ++c) {
    for (const NodeIndex node : global.cell(c)) {
      if (node < 0 || node >= n) {
        throw InputError(
            SourceLocation{global.source, std::nullopt, std::nullopt, fmt::format("cells[{}]", c)},
            fmt::format("node {} out of range 0 .. {}", node, n - 1));
      }
    }
  }
  for (const auto& marker : global.markers) {
    for (std::size_t f = 0; f < marker.face_count(); ++f) {
      for (const NodeIndex node : marker.face(f)) {
        if (node < 0 || node >= n) {
          throw InputError(SourceLocation{global.source, std::nullopt, std::nullopt,
                                          fmt::format("markers.{}.faces[{}]", marker.name, f)},
                           fmt::format("node {} out of range 0 .. {}", node, n - 1));
        }
      }
    }
  }
}

// Every rank's part, built on the root.
std::vector<LocalMesh> split(const Mesh& global, int ranks) {
  check_node_indices(global);
  const std::vector<int> part = partition_nodes(global, ranks);
  const std::size_t n = global.node_count();
  const auto r_count = static_cast<std::size_t>(ranks);

  // Owned nodes per rank in increasing global id; a node's index among its owner's.
  std::vector<std::vector<NodeIndex>> owned(r_count);
  std::vector<LocalIndex> owned_local(n);
  for (std::size_t g = 0; g < n; ++g) {
    auto& list = owned[static_cast<std::size_t>(part[g])];
    owned_local[g] = static_cast<LocalIndex>(list.size());
    list.push_back(static_cast<NodeIndex>(g));
  }
  // Cells and marker faces go to every rank owning one of their nodes.
  std::vector<int> seen(r_count, -1);
  const auto for_each_owner = [&](std::span<const NodeIndex> nodes, int item, auto&& visit) {
    for (const NodeIndex node : nodes) {
      const int r = part[static_cast<std::size_t>(node)];
      if (seen[static_cast<std::size_t>(r)] != item) {
        seen[static_cast<std::size_t>(r)] = item;
        visit(static_cast<std::size_t>(r));
      }
    }
  };
  std::vector<std::vector<std::size_t>> cells(r_count);
  int item = 0;
  for (std::size_t c = 0; c < global.cell_count(); ++c) {
    for_each_owner(global.cell(c), item++, [&](std::size_t r) { cells[r].push_back(c); });
  }
  // faces[m][r]: marker m's faces for rank r.
  std::vector<std::vector<std::vector<std::size_t>>> faces(global.markers.size());
  for (std::size_t m = 0; m < global.markers.size(); ++m) {
    faces[m].resize(r_count);
    const auto& marker = global.markers[m];
    for (std::size_t f = 0; f < marker.face_count(); ++f) {
      for_each_owner(marker.face(f), item++, [&](std::size_t r) { faces[m][r].push_back(f); });
    }
  }

  std::vector<LocalMesh> locals(r_count);
  std::vector<std::map<int, std::vector<LocalIndex>>> sends(r_count);
  std::vector<NodeIndex> local_of(n, -1);
  for (std::size_t r = 0; r < r_count; ++r) {
    LocalMesh& local = locals[r];
    Mesh& mesh = local.mesh;
    mesh.dimension = global.dimension;
    mesh.source = global.source;
    local.owned_count = static_cast<LocalIndex>(owned[r].size());
    std::vector<NodeIndex> halo;
    for (const std::size_t c : cells[r]) {
      for (const NodeIndex g : global.cell(c)) {
        if (part[static_cast<std::size_t>(g)] != static_cast<int>(r)) halo.push_back(g);
      }
    }
    std::sort(halo.begin(), halo.end());
    halo.erase(std::unique(halo.begin(), halo.end()), halo.end());

    local.global_ids.reserve(owned[r].size() + halo.size());
    for (const NodeIndex g : owned[r]) local.global_ids.push_back(g);
    for (const NodeIndex g : halo) local.global_ids.push_back(g);
    mesh.nodes.reserve(local.global_ids.size());
    for (std::size_t l = 0; l < local.global_ids.size(); ++l) {
      const auto g = static_cast<std::size_t>(local.global_ids[l]);
      local_of[g] = static_cast<NodeIndex>(l);
      mesh.nodes.push_back(global.nodes[g]);
    }

    std::vector<NodeIndex> nodes;
    for (const std::size_t c : cells[r]) {
      nodes.clear();
      for (const NodeIndex g : global.cell(c)) nodes.push_back(local_of[g]);
      mesh.add_cell(global.cell_types[c], nodes);
    }
    for (std::size_t m = 0; m < global.markers.size(); ++m) {
      const auto& marker = global.markers[m];
      BoundaryMarker& out = mesh.markers.emplace_back();
      out.name = marker.name;
      for (const std::size_t f : faces[m][r]) {
        nodes.clear();
        for (const NodeIndex g : marker.face(f)) {
          if (local_of[g] < 0) {
            throw InputError(
                SourceLocation{global.source, std::nullopt, std::nullopt,
                               fmt::format("markers.{}.faces[{}]", marker.name, f)},
                fmt::format("node {} of this boundary face belongs to no cell next to the face's "
                            "other nodes: the face is no face of any cell",
                            g));
          }
          nodes.push_back(local_of[g]);
        }
        out.add_face(marker.face_types[f], nodes);
      }
    }

    // Halo node g of rank r comes from its owner, which sends it in the same (increasing g)
    // order in which r lists it.
    std::map<int, std::vector<LocalIndex>> recvs;
    for (std::size_t h = 0; h < halo.size(); ++h) {
      const auto g = static_cast<std::size_t>(halo[h]);
      const int owner = part[g];
      recvs[owner].push_back(
          static_cast<LocalIndex>(local.owned_count + static_cast<LocalIndex>(h)));
      sends[static_cast<std::size_t>(owner)][static_cast<int>(r)].push_back(owned_local[g]);
    }
    for (auto& [neighbour, list] : recvs) {
      local.halo.ranks.push_back(neighbour);
      local.halo.recv.push_back(std::move(list));
    }
    for (const auto& g : local.global_ids) local_of[static_cast<std::size_t>(g)] = -1;
  }
  // Merge the send lists into each pattern (a rank may send to one it receives nothing from).
  for (std::size_t r = 0; r < r_count; ++r) {
    HaloPattern& pattern = locals[r].halo;
    HaloPattern merged;
    std::map<int, std::size_t> at;
    for (std::size_t k = 0; k < pattern.ranks.size(); ++k) at[pattern.ranks[k]] = k;
    for (const auto& [neighbour, list] : sends[r]) at.try_emplace(neighbour, pattern.ranks.size());
    for (const auto& [neighbour, k] : at) {
      merged.ranks.push_back(neighbour);
      merged.recv.push_back(k < pattern.ranks.size() ? std::move(pattern.recv[k])
                                                     : std::vector<LocalIndex>{});
      auto found = sends[r].find(neighbour);
      merged.send.push_back(found != sends[r].end() ? std::move(found->second)
                                                    : std::vector<LocalIndex>{});
    }
    pattern = std::move(merged);
  }
  return locals;
}

// The three messages of one part: integers, coordinates, cell and face types.
struct Packed {
  std::vector<std::int64_t> integers;
  std::vector<double> reals;
  std::vector<std::uint8_t> bytes;
};

template <typename T>
void put_list(std::vector<std::int64_t>& out, const std::vector<T>& list) {
  out.push_back(static_cast<std::int64_t>(list.size()));
  for (const T& value : list) out.push_back(static_cast<std::int64_t>(value));
}

Packed pack(const LocalMesh& local) {
  Packed p;
  const Mesh& mesh = local.mesh;
  p.integers.push_back(local.owned_count);
  put_list(p.integers, local.global_ids);
  put_list(p.integers, mesh.cell_offsets);
  put_list(p.integers, mesh.cell_nodes);
  for (const auto& marker : mesh.markers) {
    put_list(p.integers, marker.face_offsets);
    put_list(p.integers, marker.face_nodes);
  }
  put_list(p.integers, local.halo.ranks);
  for (std::size_t k = 0; k < local.halo.ranks.size(); ++k) {
    put_list(p.integers, local.halo.send[k]);
    put_list(p.integers, local.halo.recv[k]);
  }
  p.reals.reserve(3 * mesh.nodes.size());
  for (const Point& x : mesh.nodes) p.reals.insert(p.reals.end(), x.begin(), x.end());
  for (const CellType type : mesh.cell_types) p.bytes.push_back(static_cast<std::uint8_t>(type));
  for (const auto& marker : mesh.markers) {
    for (const FaceType type : marker.face_types)
      p.bytes.push_back(static_cast<std::uint8_t>(type));
  }
  return p;
}

class Reader {
 public:
  explicit Reader(const std::vector<std::int64_t>& data) : data_(data) {}
  std::int64_t next() {
    if (at_ >= data_.size()) throw std::runtime_error("distribute_mesh: truncated mesh message");
    return data_[at_++];
  }
  template <typename T>
  std::vector<T> list() {
    const auto size = static_cast<std::size_t>(next());
    if (size > data_.size() - at_)
      throw std::runtime_error("distribute_mesh: truncated mesh message");
    std::vector<T> out(size);
    for (auto& value : out) value = static_cast<T>(data_[at_++]);
    return out;
  }

 private:
  const std::vector<std::int64_t>& data_;
  std::size_t at_ = 0;
};

LocalMesh unpack(const Packed& p, const Mesh& shape) {
  LocalMesh local;
  Mesh& mesh = local.mesh;
  mesh.dimension = shape.dimension;
  mesh.source = shape.source;
  Reader in(p.integers);
  local.owned_count = static_cast<LocalIndex>(in.next());
  local.global_ids = in.list<std::int64_t>();
  mesh.cell_offsets = in.list<NodeIndex>();
  mesh.cell_nodes = in.list<NodeIndex>();
  std::size_t byte = 0;
  const auto take_byte = [&] {
    if (byte >= p.bytes.size()) throw std::runtime_error("distribute_mesh: truncated type message");
    return p.bytes[byte++];
  };
  mesh.cell_types.resize(mesh.cell_offsets.size() - 1);
  for (auto& type : mesh.cell_types) type = static_cast<CellType>(take_byte());
  for (const auto& named : shape.markers) {
    BoundaryMarker& marker = mesh.markers.emplace_back();
    marker.name = named.name;
    marker.face_offsets = in.list<NodeIndex>();
    marker.face_nodes = in.list<NodeIndex>();
    marker.face_types.resize(marker.face_offsets.size() - 1);
    for (auto& type : marker.face_types) type = static_cast<FaceType>(take_byte());
  }
  local.halo.ranks = in.list<int>();
  for (std::size_t k = 0; k < local.halo.ranks.size(); ++k) {
    local.halo.send.push_back(in.list<LocalIndex>());
    local.halo.recv.push_back(in.list<LocalIndex>());
  }
  if (p.reals.size() != 3 * local.global_ids.size()) {
    throw std::runtime_error("distribute_mesh: coordinate message does not match the node count");
  }
  mesh.nodes.resize(local.global_ids.size());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    mesh.nodes[n] = {p.reals[3 * n], p.reals[3 * n + 1], p.reals[3 * n + 2]};
  }
  return local;
}

void send_part(const LocalMesh& local, int to, MPI_Comm comm) {
  const Packed p = pack(local);
  check_distribute_mpi(MPI_Send(p.integers.data(), message_count(p.integers.size()), MPI_INT64_T,
                                to, kIntegersTag, comm),
                       "MPI_Send");
  check_distribute_mpi(
      MPI_Send(p.reals.data(), message_count(p.reals.size()), MPI_DOUBLE, to, kRealsTag, comm),
      "MPI_Send");
  check_distribute_mpi(
      MPI_Send(p.bytes.data(), message_count(p.bytes.size()), MPI_BYTE, to, kBytesTag, comm),
      "MPI_Send");
}

template <typename T>
std::vector<T> receive(int from, int tag, MPI_Datatype type, MPI_Comm comm) {
  MPI_Status status;
  check_distribute_mpi(MPI_Probe(from, tag, comm, &status), "MPI_Probe");
  int count = 0;
  check_distribute_mpi(MPI_Get_count(&status, type, &count), "MPI_Get_count");
  std::vector<T> data(static_cast<std::size_t>(count));
  check_distribute_mpi(MPI_Recv(data.data(), count, type, from, tag, comm, MPI_STATUS_IGNORE),
                       "MPI_Recv");
  return data;
}

// What every rank knows of the global mesh before its part arrives: dimension, source, marker
// names (so that all ranks list the same markers in the same order), or the root's error.
struct Shape {
  bool failed = false;
  std::string error;
  Mesh mesh;  // no nodes or cells
};

void broadcast_string(std::string& text, int root, MPI_Comm comm) {
  auto size = static_cast<std::int64_t>(text.size());
  check_distribute_mpi(MPI_Bcast(&size, 1, MPI_INT64_T, root, comm), "MPI_Bcast");
  text.resize(static_cast<std::size_t>(size));
  check_distribute_mpi(MPI_Bcast(text.data(), message_count(text.size()), MPI_CHAR, root, comm),
                       "MPI_Bcast");
}

void broadcast_shape(Shape& shape, int root, MPI_Comm comm) {
  std::int64_t header[3] = {shape.failed ? 1 : 0, shape.mesh.dimension,
                            static_cast<std::int64_t>(shape.mesh.markers.size())};
  check_distribute_mpi(MPI_Bcast(header, 3, MPI_INT64_T, root, comm), "MPI_Bcast");
  shape.failed = header[0] != 0;
  shape.mesh.dimension = static_cast<int>(header[1]);
  broadcast_string(shape.error, root, comm);
  broadcast_string(shape.mesh.source, root, comm);
  shape.mesh.markers.resize(static_cast<std::size_t>(header[2]));
  for (auto& marker : shape.mesh.markers) broadcast_string(marker.name, root, comm);
}

}  // namespace

LocalMesh distribute_mesh(const Mesh& global, MPI_Comm comm, int root) {
  int rank = 0;
  int size = 1;
  check_distribute_mpi(MPI_Comm_rank(comm, &rank), "MPI_Comm_rank");
  check_distribute_mpi(MPI_Comm_size(comm, &size), "MPI_Comm_size");
  if (root < 0 || root >= size) {
    throw std::invalid_argument(
        fmt::format("distribute_mesh: root {} not in 0 .. {}", root, size - 1));
  }

  Shape shape;
  std::vector<LocalMesh> locals;
  std::exception_ptr root_error;
  if (rank == root) {
    shape.mesh.dimension = global.dimension;
    shape.mesh.source = global.source;
    for (const auto& marker : global.markers) shape.mesh.markers.emplace_back().name = marker.name;
    try {
      locals = split(global, size);
    } catch (const std::exception& error) {
      shape.failed = true;
      shape.error = error.what();
      root_error = std::current_exception();
    }
  }
  broadcast_shape(shape, root, comm);
  if (root_error) std::rethrow_exception(root_error);
  if (shape.failed) throw std::runtime_error(shape.error);

  if (rank == root) {
    for (int r = 0; r < size; ++r) {
      if (r != root) send_part(locals[static_cast<std::size_t>(r)], r, comm);
    }
    return std::move(locals[static_cast<std::size_t>(root)]);
  }
  Packed p;
  p.integers = receive<std::int64_t>(root, kIntegersTag, MPI_INT64_T, comm);
  p.reals = receive<double>(root, kRealsTag, MPI_DOUBLE, comm);
  p.bytes = receive<std::uint8_t>(root, kBytesTag, MPI_BYTE, comm);
  return unpack(p, shape.mesh);
}

}  // namespace vft::solver
