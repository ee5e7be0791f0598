#include "stn/dimacs_reader.hpp"

#include <charconv>
#include <cstdint>

#include "stn/distance_graph.hpp"

namespace stn {

namespace {

/// The most timepoints a DIMACS `p` line may declare; each costs a name in memory.
constexpr std::uint64_t kMaxNodes = 100'000'000;

/// Reads the whitespace-separated fields of one line, knowing where each starts.
class LineReader {
 public:
  LineReader(std::string_view line, std::uint64_t line_number)
      : line_(line), line_number_(line_number) {}

  /// The next field, or an empty view at the end of the line.
  std::string_view field() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    field_start_ = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_])) ++pos_;
    return line_.substr(field_start_, pos_ - field_start_);
  }
  /// The rest of the line after the current field, without surrounding blanks.
  std::string_view rest() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    auto tail = line_.substr(pos_);
    while (!tail.empty() && is_space(tail.back())) tail.remove_suffix(1);
    field_start_ = pos_;
    return tail;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(message, Place{line_number_, field_start_ + 1});
  }
  std::uint64_t unsigned_field(const char* what) {
    const auto f = field();
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
    if (f.empty()) fail(std::string("expected ") + what + ", got end of line");
    if (ec == std::errc::result_out_of_range)
      fail(std::string(what) + " " + std::string(f) + " is out of range");
    if (ec != std::errc{} || end != f.data() + f.size())
      fail(std::string("expected ") + what + ", got " + quote_name(f));
    return value;
  }
  Ticks ticks_field(const char* what) {
    const auto f = field();
    Ticks value = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
    if (f.empty()) fail(std::string("expected ") + what + ", got end of line");
    if (ec == std::errc::result_out_of_range || (ec == std::errc{} && value == INT64_MIN)) {
      fail(std::string(what) + " " + std::string(f) + " does not fit in int64 ticks");
    }
    if (ec != std::errc{} || end != f.data() + f.size()) {
      fail(std::string("expected an integer ") + what + ", got " + quote_name(f));
    }
    return value;
  }
  void end_of_line() {
    if (const auto f = field(); !f.empty())
      fail("unexpected " + quote_name(f) + " at the end of the line");
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  std::string_view line_;
  std::uint64_t line_number_;
  std::size_t pos_ = 0;
  std::size_t field_start_ = 0;
};

struct DimacsState {
  bool has_problem = false;
  std::uint64_t nodes = 0;
  std::uint64_t arcs_declared = 0;
  std::uint64_t problem_line = 0;
  std::size_t text_size = 0;
  std::vector<std::string> names;  // empty, or one per node
  std::string origin_name;
  Network network;
};

TimepointId node_field(LineReader& line, const DimacsState& state) {
  const auto node = line.unsigned_field("a node number");
  if (node < 1 || node > state.nodes) {
    line.fail("node " + std::to_string(node) + " is out of range 1.." +
              std::to_string(state.nodes) + " (the p line declares " + std::to_string(state.nodes) +
              " nodes)");
  }
  return static_cast<TimepointId>(node - 1);
}

void read_problem(LineReader& line, DimacsState& state, std::uint64_t line_number) {
  if (state.has_problem)
    line.fail("a second p line (the first is on line " + std::to_string(state.problem_line) + ")");
  if (const auto kind = line.field(); kind != "sp")
    line.fail("expected \"p sp NODES ARCS\", got problem type " + quote_name(kind));
  state.nodes = line.unsigned_field("the number of nodes");
  if (state.nodes > kMaxNodes)
    line.fail("too many nodes: " + std::to_string(state.nodes) + " (at most " +
              std::to_string(kMaxNodes) + ")");
  state.arcs_declared = line.unsigned_field("the number of arcs");
  line.end_of_line();
  // An arc line takes at least 8 bytes: a p line that overstates the count cannot make us reserve
  // more.
  state.network.constraints.reserve(
      std::min<std::uint64_t>(state.arcs_declared, state.text_size / 8));
  state.has_problem = true;
  state.problem_line = line_number;
}

void read_comment(LineReader& line, DimacsState& state) {
  const auto word = line.field();
  if (word == "decimals") {
    const auto decimals = line.unsigned_field("a number of decimal places");
    if (decimals > kMaxDecimals)
      line.fail("more than " + std::to_string(kMaxDecimals) + " decimal places");
    state.network.decimals = static_cast<int>(decimals);
  } else if (word == "name") {
    state.network.name = line.rest();
  } else if (word == "units") {
    state.network.units = line.rest();
  } else if (word == "origin") {
    state.origin_name = line.rest();
  }
}

void read_line(LineReader& line, DimacsState& state, std::uint64_t line_number) {
  const auto kind = line.field();
  if (kind.empty() || kind == "c") return kind.empty() ? void() : read_comment(line, state);
  if (kind == "p") return read_problem(line, state, line_number);
  if (kind != "a" && kind != "n")
    line.fail("unknown line type " + quote_name(kind) + " (expected c, p, n or a)");
  if (!state.has_problem)
    line.fail("a line " + quote_name(kind) + " before the \"p sp NODES ARCS\" line");
  if (kind == "n") {
    const auto node = node_field(line, state);
    const auto name = line.rest();
    if (name.empty()) line.fail("expected a name after the node number");
    if (state.names.empty()) state.names.resize(state.nodes);
    state.names[node] = name;
    return;
  }
  const auto from = node_field(line, state);
  const auto to = node_field(line, state);
  const auto weight = line.ticks_field("weight");
  line.end_of_line();
  if (state.network.constraints.size() >= kMaxConstraints) line.fail("too many arcs");
  state.network.constraints.push_back(Constraint{from, to, std::nullopt, weight});
}

/// Names nodes in node order, so that node k has id k - 1; numbers need no duplicate check.
void name_nodes(DimacsState& state) {
  auto& timepoints = state.network.timepoints;
  if (state.names.empty()) {
    for (std::uint64_t v = 0; v < state.nodes; ++v) timepoints.append_new(std::to_string(v + 1));
  }
  for (std::uint64_t v = 0; v < state.nodes && !state.names.empty(); ++v) {
    const auto name = state.names[v].empty() ? std::to_string(v + 1) : state.names[v];
    if (timepoints.intern(name) != v) {
      throw Error("two nodes are named " + quote_name(name) + " (node " + std::to_string(v + 1) +
                  " and an earlier one)");
    }
  }
  if (!state.origin_name.empty()) {
    state.network.origin = state.network.timepoints.find(state.origin_name);
    if (!state.network.origin)
      throw Error("the origin " + quote_name(state.origin_name) + " is not a node");
  }
}

}  // namespace

ParseResult read_dimacs(std::string_view text) {
  DimacsState state;
  state.text_size = text.size();
  std::size_t start = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  std::uint64_t line_number = 0;
  while (start < text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    LineReader line(text.substr(start, end - start), line_number);
    read_line(line, state, line_number);
    start = end + 1;
  }
  if (!state.has_problem) throw Error("no \"p sp NODES ARCS\" line", place_at(text, text.size()));
  if (state.network.constraints.size() != state.arcs_declared) {
    throw Error("the p line declares " + std::to_string(state.arcs_declared) +
                    " arcs, the file has " + std::to_string(state.network.constraints.size()),
                Place{state.problem_line, 1});
  }
  name_nodes(state);
  return {std::move(state.network), {}, std::nullopt};
}

}  // namespace stn
