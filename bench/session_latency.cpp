// The library's own time per request of an incremental network, without JSON or pipes:
//   stn_session_latency NETWORK.json STREAM
// STREAM holds one request per line, as bench/session_stream.py writes it in plain words:
// `add ID FROM TO LOWER UPPER`, `remove ID`, `bound FROM TO`, `push`, `pop` (integer bounds).
// Each is run on stn::IncrementalNetwork and timed; the program prints, per op,
// `OP COUNT MEDIAN_US P99_US TOTAL_MS`, and `refused N` (the adds that conflicted).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "stn/algorithms/consistency.hpp"
#include "stn/algorithms/incremental.hpp"
#include "stn/base/input.hpp"
#include "stn/io/reader.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: stn_session_latency NETWORK.json STREAM\n");
    return 2;
  }
  auto network = stn::read_network(stn::Input::open(argv[1])).network;
  const auto graph = stn::distance_graph(network);
  auto start = stn::check_network(network, graph);
  if (!start.consistent()) return std::fprintf(stderr, "inconsistent\n"), 1;
  stn::IncrementalNetwork engine(std::move(network), std::move(start.potential));
  std::map<std::string, std::vector<double>> took;
  std::ifstream stream(argv[2]);
  std::string line, op, id, from, to;
  long long lower = 0, upper = 0;
  std::size_t refused = 0;
  while (std::getline(stream, line)) {
    std::istringstream words(line);
    words >> op;
    const auto started = std::chrono::steady_clock::now();
    if (op == "add") {
      words >> id >> from >> to >> lower >> upper;
      stn::Annotation annotation;
      annotation.id = id;
      const stn::Constraint c{engine.timepoint(from), engine.timepoint(to), stn::Ticks{lower},
                              stn::Ticks{upper}};
      if (engine.add(c, std::move(annotation))) ++refused;
    } else if (op == "remove") {
      words >> id;
      if (const auto slot = engine.find(id)) engine.remove(*slot);
    } else if (op == "bound") {
      words >> from >> to;
      const auto a = *engine.network().timepoints.find(from);
      const auto b = *engine.network().timepoints.find(to);
      (void)engine.distance(a, b);
      (void)engine.distance(b, a);
    } else if (op == "push") {
      engine.push();
    } else if (op == "pop") {
      (void)engine.pop();
    }
    const std::chrono::duration<double, std::micro> elapsed =
        std::chrono::steady_clock::now() - started;
    took[op].push_back(elapsed.count());
  }
  for (auto& [name, times] : took) {
    std::sort(times.begin(), times.end());
    double total = 0;
    for (const auto t : times) total += t;
    std::printf("%s %zu %.3f %.3f %.1f\n", name.c_str(), times.size(), times[times.size() / 2],
                times[static_cast<std::size_t>(0.99 * static_cast<double>(times.size() - 1))],
                total / 1000);
  }
  std::printf("refused %zu\n", refused);
  return 0;
}
