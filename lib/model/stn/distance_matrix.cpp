#include "stn/distance_matrix.hpp"

#include "stn/error.hpp"

namespace stn {

DistanceMatrix::DistanceMatrix(std::uint32_t n) : n_(n), cells_(std::size_t{n} * n, kUnbounded) {}

void DistanceMatrix::throw_unrepresentable() {
  throw Error("arithmetic overflow: a distance reaches the int64 limit of ticks");
}

}  // namespace stn
