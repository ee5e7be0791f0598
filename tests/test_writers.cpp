#include <doctest/doctest.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>

#include "oracle.hpp"
#include "stn/apsp_writer.hpp"
#include "stn/dimacs_reader.hpp"
#include "stn/dimacs_writer.hpp"
#include "stn/distance_graph.hpp"
#include "stn/json_reader.hpp"
#include "stn/json_writer.hpp"
#include "stn/pair_naming.hpp"

using namespace stn;

namespace {

bool same_constraints(const Network& a, const Network& b) {
  if (a.constraints.size() != b.constraints.size()) return false;
  const auto text = [](const Network& n, std::optional<Ticks> t) {
    return t ? n.decimal_text(*t) : "null";
  };
  for (std::size_t i = 0; i < a.constraints.size(); ++i) {
    const auto &x = a.constraints[i], &y = b.constraints[i];
    if (a.timepoints.name(x.from) != b.timepoints.name(y.from) ||
        a.timepoints.name(x.to) != b.timepoints.name(y.to) ||
        text(a, x.lower) != text(b, y.lower) || text(a, x.upper) != text(b, y.upper)) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("json_writer::write_json round trip") {
  std::mt19937_64 rng(3);
  for (int round = 0; round < 300; ++round) {
    auto network =
        test::random_network(rng, {.max_timepoints = 8, .consistent = false, .decimals = true});
    if (network.constraints.empty()) continue;
    network.name = "n\"ame\n";
    network.annotations.assign(network.constraints.size(),
                               Annotation{"id\\", "label\t", "{\"k\":[1]}"});
    const auto text = test::written([&](Output& out) { write_json(out, network); });
    const auto back = test::read_json_text(text).network;
    CHECK(back.name == network.name);
    CHECK(back.origin == network.origin);
    CHECK(back.annotations[0].id == "id\\");
    CHECK(back.annotations[0].meta == "{\"k\":[1]}");
    CHECK(same_constraints(network, back));
  }
}

TEST_CASE("json_writer::json_quote") {
  CHECK(json_quote("a\"b\\c\x01") == "\"a\\\"b\\\\c\\u0001\"");
}

TEST_CASE("dimacs_writer::write_dimacs keeps the distance graph") {
  const auto network = test::make_network({{"A", "B", "5", "15"}, {"B", "C", "-", "25"}}, 1);
  const auto text = test::written([&](Output& out) { write_dimacs(out, network); });
  CHECK(text == "c decimals 1\np sp 3 3\nn 1 A\nn 2 B\nn 3 C\na 1 2 15\na 2 1 -5\na 2 3 25\n");
  const auto back = test::read_dimacs_text(text).network;
  CHECK(back.decimals == 1);
  CHECK(back.timepoints.name(2) == "C");
  CHECK(back.constraints.size() == 3);
}

TEST_CASE("dimacs_writer::arcs in a shuffled order read back as the same distance graph") {
  std::mt19937_64 rng(18);
  int moved = 0;
  for (int round = 0; round < 200; ++round) {
    const auto network = test::random_network(rng, test::consistent_options(round, 3, 4, 12));
    const auto sorted_arcs = [](const Network& n) {
      std::vector<std::tuple<std::string, std::string, Ticks>> arcs;
      const auto graph = distance_graph(n);
      for (TimepointId v = 0; v < graph.size(); ++v) {
        for (const auto& arc : graph.out(v))
          arcs.emplace_back(n.timepoints.name(v), n.timepoints.name(arc.head), arc.weight);
      }
      std::sort(arcs.begin(), arcs.end());
      return arcs;
    };
    const auto grouped = test::written([&](Output& out) { write_dimacs(out, network); });
    const auto shuffled = test::written([&](Output& out) { write_dimacs(out, network, rng()); });
    const auto back = test::read_dimacs_text(shuffled).network;
    CHECK(sorted_arcs(back) == sorted_arcs(network));
    moved += shuffled != grouped ? 1 : 0;
  }
  CHECK(moved > 100);  // the order really changes
}

TEST_CASE("apsp_writer::the minimal network as JSON reads back as the all-pairs network") {
  std::mt19937_64 rng(3);
  for (int round = 0; round < 200; ++round) {
    const auto input = test::random_network(rng, test::consistent_options(round, 2, 3, 7));
    const auto oracle = test::floyd_warshall(input);
    DistanceMatrix d(static_cast<std::uint32_t>(input.timepoints.size()));
    for (TimepointId i = 0; i < d.size(); ++i) {
      for (TimepointId j = 0; j < d.size(); ++j) {
        if (oracle.d[i][j]) d.set(i, j, static_cast<Ticks>(*oracle.d[i][j]));
      }
    }
    const auto text = test::written([&](Output& out) { write_apsp_json(out, input, d); });
    CHECK(same_constraints(test::read_json_text(text).network, pair_network(input, d)));
  }
}

TEST_CASE("apsp_writer::write_apsp_table") {
  const auto input = test::make_network({{"A", "B", "1", "5"}});
  DistanceMatrix d(2);
  d.set(0, 0, 0);
  d.set(1, 1, 0);
  d.set(0, 1, 5);
  d.set(1, 0, -1);
  CHECK(test::written([&](Output& out) { write_apsp_table(out, input, d); }) ==
        "    A   B\nA   0   5\nB   -1  0\n");
}

TEST_CASE("json_writer::JsonBuilder") {
  auto inner = JsonBuilder::array();
  inner.item("1").item("null");
  CHECK(JsonBuilder::object().string("a", "x\"y").raw("b", inner.text()).text() ==
        R"({"a": "x\"y", "b": [1, null]})");
  CHECK(JsonBuilder::object().text() == "{}");
}
