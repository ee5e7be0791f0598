#include "stn/distance_matrix.hpp"

#include "stn/error.hpp"

namespace stn {
inline namespace STN_TICKS {

DistanceMatrix::DistanceMatrix(std::uint32_t n) : n_(n), cells_(std::size_t{n} * n, kUnbounded) {}

void DistanceMatrix::throw_unrepresentable() {
  throw Error(std::string("arithmetic overflow: a distance reaches the ") + kTicksName +
              " limit of ticks");
}

}  // namespace STN_TICKS
}  // namespace stn
