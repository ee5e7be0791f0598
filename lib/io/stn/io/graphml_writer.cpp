/// The CSTNU Tool's GraphML written as its reader (TNGraphMLReader) loads it.

#include <map>
#include <optional>
#include <set>

#include "stn/io/graphml.hpp"
#include "stn/io/xml.hpp"

namespace stn {
inline namespace STN_TICKS {

namespace {

void add_key(pugi::xml_node& root, const char* id, const char* kind, const char* description,
             const char* fallback) {
  auto key = root.append_child("key");
  key.append_attribute("id") = id;
  key.append_attribute("for") = kind;
  key.append_child("desc").text() = description;
  key.append_child("default").text() = fallback;
}

void add_data(pugi::xml_node& element, const char* key, const std::string& value) {
  auto data = element.append_child("data");
  data.append_attribute("key") = key;
  data.text() = value.c_str();
}

/// The network as the CSTNU Tool holds it: one edge per ordered pair of nodes, a contingent
/// link's two edges carrying its cases, no node that activates two links, and none that
/// activates a link and is another's contingent end (the Tool reads it, but its RUL2021,
/// RUL2018 and FD_STNU then call a chain of two links whose sum breaks a requirement
/// controllable; its Morris2014 does not). Where the network has what the Tool refuses or
/// misreads, an equivalent one: an activation tied at distance 0 to a new node that takes the
/// link, or the requirement that would lie beside a contingent edge (when it is tighter than
/// the link itself).
class ToolGraph {
 public:
  explicit ToolGraph(const Network& network) {
    for (TimepointId v = 0; v < network.timepoints.size(); ++v)
      names_.push_back(network.timepoints.name(v));
    taken_.insert(names_.begin(), names_.end());
    std::vector<bool> activates(network.timepoints.size(), false);
    std::vector<bool> contingent_end(network.timepoints.size(), false);
    for (std::size_t i = 0; i < network.constraints.size(); ++i) {
      if (network.is_contingent(i)) contingent_end[network.constraints[i].to] = true;
    }
    // The links first: each needs its own activation node, one the agent executes.
    for (std::size_t i = 0; i < network.constraints.size(); ++i) {
      if (!network.is_contingent(i)) continue;
      const auto& c = network.constraints[i];
      auto start = c.from;
      // The link starts at a twin of its activation when that is another link's contingent
      // end, or activates a link already, or when the link's edges would lie on the pairs of
      // another link's (two links between the same two timepoints, in turn).
      if (contingent_end[start]) {
        start = twin(start);
        ++chained_links_;
      } else if (activates[start] || edges_.count({start, c.to}) > 0 ||
                 edges_.count({c.to, start}) > 0) {
        start = twin(start);
        ++moved_links_;
      }
      activates[c.from] = true;
      contingent(start, c.to, "LC(" + names_[c.to] + "):" + integer_text(*c.lower), *c.upper);
      contingent(c.to, start, "UC(" + names_[c.to] + "):" + integer_text(-*c.upper), -*c.lower);
    }
    for (std::size_t i = 0; i < network.constraints.size(); ++i) {
      const auto& c = network.constraints[i];
      if (network.is_contingent(i) || made_by_z_rule(network, i)) continue;
      if (c.upper) requirement(c.from, c.to, *c.upper);
      if (c.lower) requirement(c.to, c.from, -*c.lower);
    }
  }

  struct Edge {
    TimepointId from = 0, to = 0;
    std::optional<Ticks> value;  ///< the requirement's weight, or the link's own for a case
    std::string labeled;         ///< a contingent edge's case: LC(C):l or UC(C):-u
  };

  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] const std::map<std::pair<TimepointId, TimepointId>, Edge>& edges() const {
    return edges_;
  }

  /// What was changed to make the network one the Tool reads, for the notes.
  void note_changes(Dropped& dropped) const {
    const auto some = [](std::size_t n, const char* one, const char* many) {
      return std::to_string(n) + " " + (n == 1 ? one : many);
    };
    if (merged_ > 0)
      dropped.push_back("merged for the CSTNU Tool, which holds one edge per ordered pair: " +
                        some(merged_, "bound", "bounds") +
                        " beside a tighter one on the same pair (the tightest kept)");
    if (implied_ > 0)
      dropped.push_back(
          "left out for the CSTNU Tool: " + some(implied_, "requirement", "requirements") +
          " beside a contingent link that implies it");
    if (moved_links_ > 0)
      dropped.push_back(
          "changed for the CSTNU Tool, which refuses a timepoint that activates two contingent "
          "links (and holds one edge per ordered pair): " +
          some(moved_links_, "link starts", "links start") +
          " at a new timepoint tied to its activation at distance 0 (an equivalent network)");
    if (chained_links_ > 0)
      dropped.push_back(
          "changed for the CSTNU Tool, whose RUL2021 misjudges a contingent link that starts at "
          "another's contingent end: " +
          some(chained_links_, "link starts", "links start") +
          " at a new timepoint tied to that end at distance 0 (an equivalent network)");
    if (moved_requirements_ > 0)
      dropped.push_back(
          "changed for the CSTNU Tool, which holds one edge per ordered pair: " +
          some(moved_requirements_, "requirement", "requirements") +
          " tighter than the contingent link beside it now from a new timepoint tied to the "
          "link's activation at distance 0 (an equivalent network)");
  }

 private:
  /// A new node at distance 0 from `v` both ways (a name the network does not use).
  TimepointId twin(TimepointId v) {
    std::string name;
    for (int k = 2;; ++k) {
      name = names_[v] + "_" + std::to_string(k);
      if (taken_.insert(name).second) break;
    }
    const auto twin = static_cast<TimepointId>(names_.size());
    names_.push_back(name);
    requirement(v, twin, 0);
    requirement(twin, v, 0);
    return twin;
  }

  void contingent(TimepointId from, TimepointId to, std::string labeled, Ticks own) {
    edges_[{from, to}] = Edge{from, to, own, std::move(labeled)};
  }

  void requirement(TimepointId from, TimepointId to, Ticks weight) {
    auto found = edges_.find({from, to});
    if (found == edges_.end()) {
      edges_[{from, to}] = Edge{from, to, weight, {}};
      return;
    }
    auto& edge = found->second;
    if (edge.labeled.empty()) {
      ++merged_;
      edge.value = std::min(*edge.value, weight);
      return;
    }
    // Beside a contingent edge, whose own weight is the link's bound on that side.
    if (weight >= *edge.value) {
      ++implied_;
      return;
    }
    ++moved_requirements_;
    const bool from_activation = edge.labeled.starts_with("LC(");
    const auto activation = from_activation ? from : to;
    auto& tied = requirement_twin_[activation];
    if (!tied) tied = twin(activation);
    if (from_activation) {
      requirement(*tied, to, weight);
    } else {
      requirement(from, *tied, weight);
    }
  }

  std::vector<std::string> names_;
  std::set<std::string> taken_;
  std::map<std::pair<TimepointId, TimepointId>, Edge> edges_;
  std::map<TimepointId, std::optional<TimepointId>> requirement_twin_;
  std::size_t merged_ = 0, implied_ = 0, moved_links_ = 0, chained_links_ = 0,
              moved_requirements_ = 0;
};

/// A node's place in the Tool's editor: a grid, a row of ten at a time.
std::string coordinate(std::size_t k) {
  return std::to_string(k * 100) + ".0";
}

}  // namespace

Dropped write_graphml(Output& out, const Network& network) {
  auto dropped =
      dropped_annotations(network, Holds{.contingent = true, .name = true, .z_rule = true});
  note_integer_ticks(network, dropped);
  note_origin_not(network, "Z", dropped);
  note_z_rule(network, dropped);
  const ToolGraph tool(network);
  tool.note_changes(dropped);
  pugi::xml_document doc;
  auto root = new_xml_document(doc, "graphml", "http://graphml.graphdrawing.org/xmlns/graphml");
  add_key(root, "nContingent", "graph", "Number of contingents in the graph", "0");
  add_key(root, "NetworkType", "graph", "Network Type", "STN");
  add_key(root, "nEdges", "graph", "Number of edges in the graph", "0");
  add_key(root, "nVertices", "graph", "Number of vertices in the graph", "0");
  add_key(root, "Name", "graph", "Graph Name", "");
  add_key(root, "x", "node", "The x coordinate for the visualization. A positive value.", "0");
  add_key(root, "y", "node", "The y coordinate for the visualization. A positive value.", "0");
  add_key(root, "Type", "edge", "Type: Possible values: contingent|requirement|derived|internal.",
          "requirement");
  add_key(root, "Value", "edge", "Value for STN edge. Format: 'integer'", "");
  add_key(root, "LabeledValue", "edge",
          "Case Value. Format: 'LC(NodeName):integer' or 'UC(NodeName):integer'", "");
  auto graph = root.append_child("graph");
  graph.append_attribute("edgedefault") = "directed";
  const auto links = network.contingent_count();
  const auto& names = tool.names();
  add_data(graph, "nContingent", std::to_string(links));
  add_data(graph, "NetworkType", links > 0 ? "STNU" : "STN");
  add_data(graph, "nEdges", std::to_string(tool.edges().size()));
  add_data(graph, "nVertices", std::to_string(names.size()));
  add_data(graph, "Name", network.name);
  for (std::size_t v = 0; v < names.size(); ++v) {
    auto node = graph.append_child("node");
    node.append_attribute("id") = names[v].c_str();
    add_data(node, "x", coordinate(v % 10));
    add_data(node, "y", coordinate(v / 10));
  }
  std::size_t count = 0;
  for (const auto& [pair, e] : tool.edges()) {
    auto edge = graph.append_child("edge");
    edge.append_attribute("id") = ("e" + std::to_string(count++)).c_str();
    edge.append_attribute("source") = names[e.from].c_str();
    edge.append_attribute("target") = names[e.to].c_str();
    if (e.labeled.empty()) {
      add_data(edge, "Type", "requirement");
      add_data(edge, "Value", integer_text(*e.value));
    } else {
      add_data(edge, "Type", "contingent");
      add_data(edge, "LabeledValue", e.labeled);
    }
  }
  save_xml(out, doc);
  return dropped;
}

}  // namespace STN_TICKS
}  // namespace stn
