// consumer FILE: reads a network in any format stn reads, checks it, and prints the answer.
#include <iostream>

#include "stn/consistency.hpp"
#include "stn/error.hpp"
#include "stn/reader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer FILE\n";
    return 2;
  }
  try {
    const auto network = stn::read_network(stn::Input::open(argv[1])).network;
    const auto result = stn::check_network(network, stn::distance_graph(network));
    if (result.consistent()) {
      std::cout << "consistent: " << network.timepoints.size() << " timepoints\n";
      return 0;
    }
    std::cout << "inconsistent: " << result.cycle->arcs.size() << " bounds conflict\n";
    return 1;
  } catch (const stn::Error& e) {
    std::cerr << "consumer: " << e.located() << "\n";
    return 2;
  }
}
