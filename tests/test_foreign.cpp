#include <doctest/doctest.h>

#include <set>
#include <tuple>

#include "oracle.hpp"
#include "stn/io/reader.hpp"
#include "stn/io/writer.hpp"
#include "stn/stnu/controllability.hpp"

using namespace stn;

namespace {

/// Marks some constraints of `network` as contingent links where the rules allow.
void add_contingent_links(Network& network, std::mt19937_64& rng) {
  network.annotations.resize(network.constraints.size());
  std::set<TimepointId> ends;
  for (std::size_t i = 0; i < network.constraints.size(); ++i) {
    auto& c = network.constraints[i];
    if (rng() % 3 != 0 || c.from == c.to || ends.count(c.to) > 0) continue;
    const auto a = static_cast<Ticks>(rng() % 20), b = static_cast<Ticks>(rng() % 20);
    c.lower = std::min(a, b), c.upper = std::max(a, b);
    network.annotations[i].contingent = true;
    ends.insert(c.to);
  }
}

using Link = std::tuple<std::string, std::string, Ticks, Ticks>;

std::set<Link> links_of(const Network& network, const std::string& prefix = "") {
  std::set<Link> links;
  for (std::size_t i = 0; i < network.constraints.size(); ++i) {
    if (!network.is_contingent(i)) continue;
    const auto& c = network.constraints[i];
    links.emplace(prefix + network.timepoints.name(c.from), prefix + network.timepoints.name(c.to),
                  *c.lower, *c.upper);
  }
  return links;
}

ParseResult written_and_read(const Network& network, FileFormat format, Dropped& dropped) {
  const auto text =
      test::written([&](Output& out) { dropped = write_network(out, network, format); });
  return read_network(Input::from_text("back", text), FileFormat::automatic, {.edges_only = true});
}

/// The HEATlab node of each timepoint: the origin is the loader's root 0, the others are
/// numbered from 1 in order.
std::vector<TimepointId> heatlab_nodes(const Network& network) {
  std::vector<TimepointId> node(network.timepoints.size());
  TimepointId next = 1;
  for (TimepointId v = 0; v < node.size(); ++v) node[v] = network.origin == v ? 0 : next++;
  return node;
}

/// What reading back a HEATlab file must give: the root 0 is the origin, whose constraints
/// were the nodes' domains; without an origin, the loader's default domain [0, inf) puts the
/// root before every node, as a virtual origin does.
Network with_heatlab_root(const Network& network) {
  const auto node = heatlab_nodes(network);
  Network expected;
  expected.decimals = network.decimals;
  expected.timepoints.intern("0");
  for (TimepointId k = 1; k < (network.origin ? node.size() : node.size() + 1); ++k)
    expected.timepoints.intern(std::to_string(k));
  for (TimepointId v = 0; v < node.size() && !network.origin; ++v)
    expected.constraints.push_back({0, node[v], Ticks{0}, Bound{}});
  for (const auto& c : network.constraints)
    expected.constraints.push_back({node[c.from], node[c.to], c.lower, c.upper});
  return expected;
}

/// Equal distances once both networks are at the same scale.
bool same_distances_at_one_scale(Network a, Network b) {
  const int decimals = std::max(a.decimals, b.decimals);
  REQUIRE_FALSE(a.rescale(decimals));
  REQUIRE_FALSE(b.rescale(decimals));
  return test::same_distances(test::floyd_warshall(a), test::floyd_warshall(b));
}

/// GraphML for the CSTNU Tool may add timepoints, each tied at distance 0 to one of the
/// network's (a second activation, or a requirement moved off a contingent edge): the same
/// distances among the network's own timepoints, and the same links with each activation
/// named as the timepoint it is tied to.
bool same_through_tool_graphml(const Network& network, const Network& back) {
  const auto d = test::floyd_warshall(network);
  const auto e = test::floyd_warshall(back);
  if (d.negative_cycle || e.negative_cycle) return d.negative_cycle == e.negative_cycle;
  const auto at = [&](TimepointId v) { return *back.timepoints.find(network.timepoints.name(v)); };
  for (TimepointId i = 0; i < network.timepoints.size(); ++i) {
    for (TimepointId j = 0; j < network.timepoints.size(); ++j) {
      if (d.d[i][j] != e.d[at(i)][at(j)]) return false;
    }
  }
  // Each link ends at the same timepoint, from its activation or one tied to it at 0.
  std::size_t links = 0;
  for (std::size_t i = 0; i < back.constraints.size(); ++i) {
    if (!back.is_contingent(i)) continue;
    ++links;
    const auto& c = back.constraints[i];
    const auto end = network.timepoints.find(back.timepoints.name(c.to));
    if (!end) return false;
    bool found = false;
    for (std::size_t k = 0; k < network.constraints.size(); ++k) {
      const auto& o = network.constraints[k];
      if (!network.is_contingent(k) || o.to != *end) continue;
      found = o.lower == c.lower && o.upper == c.upper && e.d[c.from][at(o.from)] == 0 &&
              e.d[at(o.from)][c.from] == 0;
    }
    if (!found) return false;
  }
  return links == network.contingent_count();
}

/// What the CSTNU Tool's checkers take for granted, and its RUL2021 needs to answer right: no
/// timepoint activates two links, and none activates one and ends another.
bool activations_apart(const Network& network) {
  std::set<TimepointId> starts, ends;
  for (std::size_t i = 0; i < network.constraints.size(); ++i) {
    if (network.is_contingent(i)) ends.insert(network.constraints[i].to);
  }
  for (std::size_t i = 0; i < network.constraints.size(); ++i) {
    if (!network.is_contingent(i)) continue;
    const auto a = network.constraints[i].from;
    if (!starts.insert(a).second || ends.count(a) > 0) return false;
  }
  return true;
}

bool controllable(const Network& network) {
  return check_dynamic_controllability(network, distance_graph(network)).controllable();
}

std::string json_text(const Network& network) {
  return test::written([&](Output& out) { (void)write_network(out, network, FileFormat::json); });
}

}  // namespace

TEST_CASE("foreign: random networks through every writer and back") {
  std::mt19937_64 rng(11);
  for (int round = 0; round < test::scaled(200); ++round) {
    auto network = test::random_network(
        rng, {.max_timepoints = 7, .consistent = round % 2 == 0, .decimals = round % 3 == 0});
    add_contingent_links(network, rng);
    const auto distances = test::floyd_warshall(network);
    for (const auto& format : network_formats()) {
      CAPTURE(format.name);
      CAPTURE(round);
      Dropped dropped;
      const auto back = written_and_read(network, format.format, dropped).network;
      if (format.format == FileFormat::heatlab) {
        CHECK(same_distances_at_one_scale(with_heatlab_root(network), back));
        const auto node = heatlab_nodes(network);
        std::set<Link> renamed;
        for (const auto& [from, to, l, u] : links_of(network)) {
          renamed.emplace(std::to_string(node[*network.timepoints.find(from)]),
                          std::to_string(node[*network.timepoints.find(to)]), l, u);
        }
        CHECK(links_of(back) == renamed);
        continue;
      }
      if (format.format == FileFormat::graphml) {
        CHECK(same_through_tool_graphml(network, back));
        CHECK(activations_apart(back));
        CHECK(controllable(back) == controllable(network));
        continue;
      }
      CHECK(back.timepoints.size() == network.timepoints.size());
      // The integer formats hold ticks; the others hold decimals, read back at the fewest
      // places that hold them.
      const bool integers =
          format.format == FileFormat::dimacs || format.format == FileFormat::plain;
      CHECK((integers ? test::same_distances(distances, test::floyd_warshall(back))
                      : same_distances_at_one_scale(network, back)));
      if (format.format == FileFormat::dimacs) {
        CHECK(links_of(back).empty());
        const bool said = std::any_of(dropped.begin(), dropped.end(), [](auto& d) {
          return d.find("contingent") != std::string::npos;
        });
        CHECK(said == (network.contingent_count() > 0));
      } else {
        CHECK(links_of(back) == links_of(network));
      }
      if (format.format == FileFormat::json) CHECK(json_text(back) == json_text(network));
    }
  }
}

namespace {

std::string foreign_error_of(const std::string& text, FileFormat format = FileFormat::automatic) {
  try {
    (void)read_network(Input::from_text("f", text), format);
  } catch (const Error& e) {
    return e.located();
  }
  return "no error";
}

const char* const kPlainHead =
    "# KIND OF NETWORK\nSTNU\n# Num Time-Points\n3\n# Num Ordinary Edges\n1\n"
    "# Num Contingent Links\n1\n# Time-Point Names\n'Z' 'A' 'C'\n";

}  // namespace

TEST_CASE("foreign: plain text as the generators write it") {
  const auto read = read_network(
      Input::from_text("f", std::string(kPlainHead) +
                                "# Ordinary Edges\n'C' 10 'Z'\n# Contingent Links\n'A' 2 5 'C'\n"
                                "# Oracles\n'O' --> 'C'\n"));
  const auto& n = read.network;
  REQUIRE(n.origin);
  CHECK(n.timepoints.name(*n.origin) == "Z");
  CHECK(n.constraints.size() == 2 + 2);  // an edge, a link, and A, C at or after Z
  CHECK(n.constraints[0].upper == 10);
  CHECK(n.is_contingent(1));
  CHECK(n.constraints[1].lower == 2);
  CHECK(n.constraints[1].upper == 5);
  REQUIRE(read.warnings.size() == 1);
  CHECK(read.warnings[0].located() == "f:16:1: section \"Oracles\" is not part of an STN: skipped");
  CHECK(n.source->where(std::vector<std::uint32_t>{0, 1, 2}) ==
        std::vector<std::string>{"f:12", "f:14", ""});
}

TEST_CASE("foreign: plain text errors") {
  const std::string head = kPlainHead;
  CHECK(
      foreign_error_of(head + "# Ordinary Edges\n'C' 10 'Q'\n# Contingent Links\n'A' 2 5 'C'\n") ==
      "f:12:8: timepoint \"Q\" is not declared");
  CHECK(foreign_error_of(head + "# Ordinary Edges\n# Contingent Links\n'A' 2 5 'C'\n") ==
        "f:6:1: the file declares 1 ordinary edges, it has 0");
  CHECK(foreign_error_of(head + "# Ordinary Edges\n'C' 1 'Z'\n# Contingent Links\n'A' 5 2 'C'\n") ==
        "f:14:1: contingent link \"A\" -> \"C\": a link has bounds 0 <= l <= u, not [5, 2]");
  CHECK(foreign_error_of(head + "# Ordinary Edges\n'C' x 'Z'\n") ==
        "f:12:5: expected a number, got \"x\"");
  CHECK(foreign_error_of("# KIND OF NETWORK\nCSTN\n") ==
        "f:2:1: this is a network of kind \"CSTN\", not an STN or STNU (conditional networks "
        "are not read)");
  CHECK(foreign_error_of("# KIND OF NETWORK\nSTN\n# Time-Point Names\n'A' 'B\n") ==
        "f:4:5: a quoted name is not closed");
  CHECK(foreign_error_of("# KIND OF NETWORK\nSTN\n# Time-Point Names\nA B\nA\n") ==
        "f:5:1: timepoint \"A\" is declared twice (first on line 4)");
}

TEST_CASE("foreign: GraphML, labelled and plain contingent links") {
  const std::string head =
      "<graphml><key id=\"Type\" for=\"edge\"><default>requirement</default></key>"
      "<graph edgedefault=\"directed\"><node id=\"A\"/><node id=\"C\"/>\n";
  const auto labelled = read_network(Input::from_text(
      "f", head + "<edge source=\"A\" target=\"C\"><data key=\"Type\">contingent</data>"
                  "<data key=\"LabeledValue\">LC(C):2</data></edge>\n"
                  "<edge source=\"C\" target=\"A\"><data key=\"Type\">contingent</data>"
                  "<data key=\"LabeledValue\">UC(C):-5</data></edge></graph></graphml>"));
  REQUIRE(labelled.network.constraints.size() == 1);
  CHECK(links_of(labelled.network) == std::set<Link>{{"A", "C", 2, 5}});
  const auto plain = read_network(Input::from_text(
      "f", head + "<edge source=\"C\" target=\"A\"><data key=\"Type\">contingent</data>"
                  "<data key=\"Value\">-2</data></edge>\n"
                  "<edge source=\"A\" target=\"C\"><data key=\"Type\">contingent</data>"
                  "<data key=\"Value\">5</data></edge></graph></graphml>"));
  CHECK(links_of(plain.network) == std::set<Link>{{"A", "C", 2, 5}});
  CHECK(foreign_error_of(head +
                         "<edge source=\"A\" target=\"C\"><data key=\"Type\">contingent</data>"
                         "<data key=\"LabeledValue\">LC(C):2</data></edge></graph></graphml>") ==
        "f:2:1: contingent link A -> C has only its lower bound (LC and UC edges come in pairs)");
  CHECK(foreign_error_of(head +
                         "<edge source=\"A\" target=\"B\"><data key=\"Value\">1</data></edge>"
                         "</graph></graphml>") == "f:2:2: timepoint \"B\" is not declared");
  CHECK(foreign_error_of(head + "<edge source=\"A\" target=\"C\">") ==
        "f:2:28: XML: Start-end tags mismatch");
  CHECK(
      foreign_error_of("<graphml><graph><data key=\"NetworkType\">CSTN</data></graph></graphml>") ==
      "f:1:18: this is a network of type \"CSTN\", not an STN or STNU (conditional networks "
      "are not read)");
}

TEST_CASE("foreign: HEATlab, with its root and its spellings of infinity") {
  const auto read = read_network(
      Input::from_text("f", R"({"nodes": [{"node_id": 1, "max_domain": Infinity}, {"node_id": 2}],
        "constraints": [{"first_node": 1, "second_node": 2, "type": "stcu",
                         "min_duration": 0.26666666666666666, "max_duration": 20.0}]})"));
  const auto& n = read.network;
  REQUIRE(n.timepoints.size() == 3);
  CHECK(n.timepoints.name(*n.origin) == "0");
  CHECK(n.decimals == 17);
  CHECK(n.decimal_text(*n.constraints[2].lower) == "0.26666666666666666");
  CHECK(n.is_contingent(2));
  CHECK_FALSE(n.constraints[0].upper.has_value());
  CHECK(
      foreign_error_of(R"({"nodes": [], "constraints": [{"first_node": 1, "second_node": 2}]})") ==
      "f:1:46: timepoint \"1\" is not declared");
  CHECK(foreign_error_of(R"({"nodes": [{"node_id": 1}], "constraints": [{"first_node": 1,
    "second_node": 1, "type": "stcx"}]})") ==
        "f:2:31: unknown constraint type \"stcx\" (expected stc or stcu)");
}

TEST_CASE("foreign: TPN XML, episodes and uncertain durations") {
  const std::string head =
      "<tpns xmlns=\"http://mers.csail.mit.edu/tpn\"><tpn><start-event>a</start-event>\n"
      "<events><event><id>a</id></event><event><id>b</id></event></events>\n";
  const auto constraint = [](const std::string& inner) {
    return "<temporal-constraints><temporal-constraint><from-event>a</from-event>"
           "<to-event>b</to-event>" +
           inner + "</temporal-constraint></temporal-constraints></tpn></tpns>";
  };
  const auto read = read_network(Input::from_text(
      "f", head + constraint("<duration><set-bounded-uncertain-duration><lower-bound>2.5"
                             "</lower-bound><upper-bound>7</upper-bound>"
                             "</set-bounded-uncertain-duration></duration>")));
  CHECK(read.network.timepoints.name(*read.network.origin) == "a");
  CHECK(links_of(read.network) == std::set<Link>{{"a", "b", 25, 70}});
  const auto open = read_network(Input::from_text(
      "f", head + constraint("<duration><bounded-duration><lower-bound>-INF</lower-bound>"
                             "<upper-bound>Infinity</upper-bound></bounded-duration></duration>")));
  CHECK_FALSE(open.network.constraints[0].lower.has_value());
  CHECK_FALSE(open.network.constraints[0].upper.has_value());
  CHECK(foreign_error_of(
            head + constraint("<duration><bounded-duration/></duration><guard><or/></guard>")) ==
        "f:3:133: a guard other than true: this is a conditional network (a TPN with choices), "
        "not an STN");
  CHECK(foreign_error_of(head +
                         constraint("<duration><probabilistic-uncertain-duration/></duration>")) ==
        "f:3:93: a duration other than bounded or set-bounded uncertain (a probabilistic TPN is "
        "not an STN)");
  CHECK(foreign_error_of(head +
                         constraint("<duration><bounded-duration><lower-bound>INF</lower-bound>"
                                    "</bounded-duration></duration>")) ==
        "f:3:121: a lower bound cannot be INF");
}
