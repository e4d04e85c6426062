#include "solver/parallel/halo_exchange.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include "solver/parallel/mpi_call.hpp"

namespace vft::solver {
namespace {

void check_halo_mpi(int status, const char* call) { check_mpi_call(status, "halo exchange", call); }

}  // namespace

HaloExchange::HaloExchange(MPI_Comm comm, HaloPattern pattern, int tag)
    : comm_(comm), pattern_(std::move(pattern)), tag_(tag) {
  const std::size_t k = pattern_.ranks.size();
  if (pattern_.send.size() != k || pattern_.recv.size() != k) {
    throw std::invalid_argument(
        fmt::format("halo exchange: {} neighbour ranks but {} send and {} receive lists", k,
                    pattern_.send.size(), pattern_.recv.size()));
  }
  for (std::size_t r = 0; r < k; ++r) {
    for (const auto* list : {&pattern_.send[r], &pattern_.recv[r]}) {
      for (const LocalIndex node : *list) {
        if (node < 0) throw std::invalid_argument("halo exchange: negative node index in pattern");
        max_node_ = std::max(max_node_, node);
      }
    }
  }
  send_buffers_.resize(k);
  recv_buffers_.resize(k);
  requests_.assign(2 * k, MPI_REQUEST_NULL);
}

HaloExchange::~HaloExchange() {
  if (in_flight_) {
    // Leaving requests active would let MPI write into freed buffers.
    MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  }
}

void HaloExchange::start(std::span<double> values, int width) {
  if (in_flight_) throw std::logic_error("halo exchange: start() while an exchange is in flight");
  if (width < 1) {
    throw std::invalid_argument(fmt::format("halo exchange: width {} < 1", width));
  }
  const auto w = static_cast<std::size_t>(width);
  if (max_node_ >= 0 && values.size() < (static_cast<std::size_t>(max_node_) + 1) * w) {
    throw std::invalid_argument(
        fmt::format("halo exchange: {} values of width {} do not reach node {} of the pattern",
                    values.size(), width, max_node_));
  }
  values_ = values;
  width_ = width;
  const std::size_t k = pattern_.ranks.size();
  for (std::size_t r = 0; r < k; ++r) {
    const std::size_t count = pattern_.recv[r].size() * w;
    if (count > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      throw std::runtime_error("halo exchange: message larger than MPI's int count");
    }
    recv_buffers_[r].resize(std::max(recv_buffers_[r].size(), count));
    check_halo_mpi(MPI_Irecv(recv_buffers_[r].data(), static_cast<int>(count), MPI_DOUBLE,
                             pattern_.ranks[r], tag_, comm_, &requests_[r]),
                   "MPI_Irecv");
  }
  for (std::size_t r = 0; r < k; ++r) {
    const auto& nodes = pattern_.send[r];
    const std::size_t count = nodes.size() * w;
    if (count > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      throw std::runtime_error("halo exchange: message larger than MPI's int count");
    }
    auto& buffer = send_buffers_[r];
    buffer.resize(std::max(buffer.size(), count));
    for (std::size_t s = 0; s < nodes.size(); ++s) {
      const double* from = values.data() + static_cast<std::size_t>(nodes[s]) * w;
      std::copy(from, from + w, buffer.data() + s * w);
    }
    check_halo_mpi(MPI_Isend(buffer.data(), static_cast<int>(count), MPI_DOUBLE, pattern_.ranks[r],
                             tag_, comm_, &requests_[k + r]),
                   "MPI_Isend");
  }
  in_flight_ = true;
}

void HaloExchange::finish() {
  if (!in_flight_) throw std::logic_error("halo exchange: finish() without start()");
  in_flight_ = false;
  check_halo_mpi(
      MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE),
      "MPI_Waitall");
  const auto w = static_cast<std::size_t>(width_);
  for (std::size_t r = 0; r < pattern_.ranks.size(); ++r) {
    const auto& nodes = pattern_.recv[r];
    for (std::size_t s = 0; s < nodes.size(); ++s) {
      const double* from = recv_buffers_[r].data() + s * w;
      std::copy(from, from + w, values_.data() + static_cast<std::size_t>(nodes[s]) * w);
    }
  }
}

}  // namespace vft::solver
