#include "stn/io/dimacs_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <deque>
#include <optional>
#include <thread>
#include <unordered_map>

#include "stn/model/distance_graph.hpp"

namespace stn {
inline namespace STN_TICKS {

namespace {

/// The most timepoints a DIMACS `p` line may declare; each costs a name in memory.
constexpr std::uint64_t kMaxNodes = 100'000'000;
/// Beyond this many nodes, a p line must also declare at least a quarter as many arcs: every
/// node costs memory, so a few bytes of `p sp 99999999 0` must not cost gigabytes.
constexpr std::uint64_t kMaxIsolatedNodes = std::uint64_t{1} << 20;
/// From this many nodes on, their names are made by a second thread while the arcs are read.
constexpr std::uint64_t kManyNodes = std::uint64_t{1} << 16;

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
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
    if (f.empty()) fail(std::string("expected ") + what + ", got end of line");
    const bool whole = end == f.data() + f.size();
    if ((ec == std::errc::result_out_of_range && whole) ||
        (ec == std::errc{} && value == INT64_MIN))
      return beyond_int64(f, what);
    if (ec != std::errc{} || !whole) {
      fail(std::string("expected an integer ") + what + ", got " + quote_name(f));
    }
    return value;
  }
  /// An integer field beyond int64 (or INT64_MIN, which cannot be negated): the int64 build
  /// leaves it to the 128-bit one, which reads it if it fits.
  Ticks beyond_int64(std::string_view f, const char* what) {
#ifdef STN_WIDE_TICKS
    if (const auto parsed = parse_decimal(f); parsed.value) {
      if (const auto ticks = checked_scale(parsed.value->mantissa, 0); ticks && *ticks != kTicksMin)
        return *ticks;
    }
    fail(std::string(what) + " " + std::string(f) + " does not fit in " + kTicksName + " ticks");
#else
    (void)f, (void)what;
    throw WiderTicksNeeded{};
#endif
  }
  void end_of_line() {
    if (const auto f = field(); !f.empty())
      fail("unexpected " + quote_name(f) + " at the end of the line");
  }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r';
  }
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
  struct NodeName {
    TimepointId node;
    std::string name;
    std::uint64_t line;
  };
  std::vector<NodeName> names;  // from `n` lines; the last one wins
  std::string origin_name;
  Network network;
};

TimepointId node_field(LineReader& line, std::uint64_t nodes) {
  const auto node = line.unsigned_field("a node number");
  if (node < 1 || node > nodes) {
    line.fail("node " + std::to_string(node) + " is out of range 1.." + std::to_string(nodes) +
              " (the p line declares " + std::to_string(nodes) + " nodes)");
  }
  return static_cast<TimepointId>(node - 1);
}

/// The constraint of the arc line after its `a`.
Constraint arc_constraint(LineReader& line, std::uint64_t nodes) {
  const auto from = node_field(line, nodes);
  const auto to = node_field(line, nodes);
  const auto weight = line.ticks_field("weight");
  line.end_of_line();
  return Constraint{from, to, std::nullopt, weight};
}

/// An arc line as programs write it, "a U V W" with single spaces, decimal digits (W of at most
/// 18, so that it fits) and an optional \r, read without LineReader's generality; nothing for
/// any other line, which LineReader then reads the same way (or explains).
std::optional<Constraint> plain_arc(std::string_view line, std::uint64_t nodes) {
  constexpr std::ptrdiff_t kMostDigits = 18;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.size() < 7 || line[0] != 'a' || line[1] != ' ') return std::nullopt;
  const char* p = line.data() + 2;
  const char* const end = line.data() + line.size();
  const auto number = [&](std::uint64_t& value) {
    const char* const first = p;
    for (value = 0; p < end && static_cast<unsigned>(*p - '0') < 10; ++p)
      value = value * 10 + (*p - '0');
    return p > first && p - first <= kMostDigits;
  };
  const auto space = [&] { return p < end && *p++ == ' '; };
  std::uint64_t from = 0, to = 0, magnitude = 0;
  if (!number(from) || !space() || !number(to) || !space()) return std::nullopt;
  const bool negative = p < end && *p == '-';
  p += negative ? 1 : 0;
  if (!number(magnitude) || p != end) return std::nullopt;
  if (from < 1 || from > nodes || to < 1 || to > nodes) return std::nullopt;
  const auto weight = static_cast<Ticks>(magnitude);
  return Constraint{static_cast<TimepointId>(from - 1), static_cast<TimepointId>(to - 1),
                    std::nullopt, negative ? -weight : weight};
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
  // An arc line takes at least 8 bytes ("a 1 2 0" and its newline; the last may have none): a
  // count the file cannot hold must not make us name millions of nodes before it is found wrong.
  const std::uint64_t room = (state.text_size + 1) / 8;
  if (state.nodes > kMaxIsolatedNodes && std::min(state.arcs_declared, room) < state.nodes / 4) {
    auto arcs = std::to_string(state.arcs_declared) + " arcs";
    if (state.arcs_declared > room) {
      arcs += " (a file of " + std::to_string(state.text_size) + " bytes holds at most " +
              std::to_string(room) + ")";
    }
    line.fail("the p line declares " + std::to_string(state.nodes) + " nodes for " + arcs +
              ": past " + std::to_string(kMaxIsolatedNodes) +
              " nodes, stn wants at least one arc per four nodes");
  }
  line.end_of_line();
  state.network.constraints.reserve(std::min(state.arcs_declared, room));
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
    const auto node = node_field(line, state.nodes);
    const auto name = line.rest();
    if (name.empty()) line.fail("expected a name after the node number");
    state.names.push_back({node, std::string(name), line_number});
    return;
  }
  const auto constraint = arc_constraint(line, state.nodes);
  if (state.network.constraints.size() >= kMaxConstraints) line.fail("too many arcs");
  state.network.constraints.push_back(constraint);
}

/// Reads the lines of text[start, end) in order, the first being line `line_number` + 1;
/// with `until_problem`, only up to the p line. Returns where it stopped.
std::size_t read_lines(std::string_view text, std::size_t start, std::size_t end,
                       DimacsState& state, std::uint64_t& line_number, const PageRelease& release,
                       bool until_problem) {
  while (start < end && !(until_problem && state.has_problem)) {
    auto stop = text.find('\n', start);
    if (stop == std::string_view::npos || stop > end) stop = end;
    ++line_number;
    release.passed(start);
    const auto text_of_line = text.substr(start, stop - start);
    start = stop + 1;
    auto& constraints = state.network.constraints;
    if (state.has_problem && constraints.size() < kMaxConstraints) {
      if (const auto arc = plain_arc(text_of_line, state.nodes)) {
        constraints.push_back(*arc);
        continue;
      }
    }
    LineReader line(text_of_line, line_number);
    read_line(line, state, line_number);
  }
  return start;
}

/// The `a` lines at the start of text[start, end), read by a second thread: their
/// constraints, and the line where they end (anything else, an error included, is left to the
/// sequential reader, which knows the line's number and the state before it).
struct ArcRun {
  std::vector<Constraint> constraints;
  std::size_t stop = 0;
  std::uint64_t lines = 0;
};

/// The constraint of an arc line however it is spelled; nothing for any other line or a line
/// in error, which the sequential reader then reads (and explains).
std::optional<Constraint> arc_of(std::string_view text_of_line, std::uint64_t nodes) {
  if (auto arc = plain_arc(text_of_line, nodes)) return arc;
  LineReader line(text_of_line, 0);
  if (line.field() != "a") return std::nullopt;
  try {
    return arc_constraint(line, nodes);
  } catch (const Error&) {
    return std::nullopt;
  }
}

ArcRun read_arc_lines(std::string_view text, std::size_t start, std::size_t end,
                      std::uint64_t nodes, std::uint64_t arcs_expected, std::stop_token cancel) {
  ArcRun run;
  run.constraints.reserve(arcs_expected);
  for (; start < end; ++run.lines) {
    if (run.lines % 4096 == 0 && cancel.stop_requested()) break;
    auto stop = text.find('\n', start);
    if (stop == std::string_view::npos || stop > end) stop = end;
    const auto arc = arc_of(text.substr(start, stop - start), nodes);
    if (!arc) break;
    run.constraints.push_back(*arc);
    start = stop + 1;
  }
  run.stop = std::min(start, end);
  return run;
}

/// Where a second thread may take over arc lines: the line start nearest the middle of
/// text[start, ..), or nothing when the rest is small, one core is all there is, the input is
/// released as it is read (the second thread would keep its half in memory), or it could hold
/// more arcs than stn takes (the one reader counts them line by line).
std::optional<std::size_t> second_half(std::string_view text, std::size_t start,
                                       const PageRelease& release) {
  constexpr std::size_t kWorthIt = std::size_t{4} << 20, kShortestArcLine = 8;
  const auto rest = text.size() - start;
  if (rest < kWorthIt || rest / kShortestArcLine >= kMaxConstraints || release.active() ||
      std::thread::hardware_concurrency() < 2) {
    return std::nullopt;
  }
  const auto middle = text.find('\n', start + (text.size() - start) / 2);
  if (middle == std::string_view::npos) return std::nullopt;
  return middle + 1;
}

/// The number a default name stands for, or 0 when `name` is not a node number.
std::uint64_t node_number(std::string_view name) {
  std::uint64_t k = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), k);
  return ec == std::errc{} && end == name.data() + name.size() && name[0] != '0' ? k : 0;
}

/// "1", "2", ...: the name of each node that has no `n` line.
std::deque<std::string> numbered_names(std::uint64_t nodes) {
  std::deque<std::string> names;
  for (std::uint64_t v = 1; v <= nodes; ++v) names.push_back(std::to_string(v));
  return names;
}

/// Names nodes in node order, so that node k has id k - 1: its `n` name or its number
/// (`numbers` holds them all). Only the given names need a duplicate check: against each other
/// and against the numbers of others.
void name_nodes(DimacsState& state, std::deque<std::string> numbers) {
  const auto by_node = [](const auto& a, const auto& b) { return a.node < b.node; };
  std::stable_sort(state.names.begin(), state.names.end(), by_node);
  std::vector<DimacsState::NodeName> last;  // one per named node, the last given
  for (auto& entry : state.names) {
    if (!last.empty() && last.back().node == entry.node) last.pop_back();
    last.push_back(std::move(entry));
  }
  std::unordered_map<std::string_view, const DimacsState::NodeName*> named;
  const auto node_text = [](const DimacsState::NodeName& n) {
    return "node " + std::to_string(std::uint64_t{n.node} + 1) + " (line " +
           std::to_string(n.line) + ")";
  };
  for (const auto& entry : last) {
    const auto [it, first] = named.emplace(entry.name, &entry);
    if (!first) {
      const auto& [earlier, later] =
          std::minmax(*it->second, entry, [](auto& a, auto& b) { return a.line < b.line; });
      throw Error("two nodes are named " + quote_name(entry.name) + ": " + node_text(earlier) +
                      " and " + node_text(later),
                  Place{later.line, 1});
    }
    // A name that is the number of another node without a name of its own is that node's.
    const auto k = node_number(entry.name);
    if (k >= 1 && k <= state.nodes && k - 1 != entry.node &&
        !std::binary_search(last.begin(), last.end(),
                            DimacsState::NodeName{static_cast<TimepointId>(k - 1), {}, 0},
                            by_node)) {
      throw Error("two nodes are named " + quote_name(entry.name) + ": node " + std::to_string(k) +
                      " (by its number) and " + node_text(entry),
                  Place{entry.line, 1});
    }
  }
  for (auto& entry : last) numbers[entry.node] = std::move(entry.name);
  state.network.timepoints = Timepoints(std::move(numbers));
  if (!state.origin_name.empty()) {
    state.network.origin = state.network.timepoints.find(state.origin_name);
    if (!state.network.origin)
      throw Error("the origin " + quote_name(state.origin_name) + " is not a node");
  }
}

}  // namespace

ParseResult read_dimacs(const Input& input) {
  const auto text = input.text();
  const auto& release = input.page_release();
  DimacsState state;
  state.text_size = text.size();
  std::size_t start = byte_order_mark(text);
  std::uint64_t line_number = 0;
  start = read_lines(text, start, text.size(), state, line_number, release, true);
  // The names of many nodes are made by another thread meanwhile (declared first: it must
  // outlive the thread).
  std::deque<std::string> numbers;
  std::jthread numbering;
  if (state.nodes >= kManyNodes && std::thread::hardware_concurrency() >= 2)
    numbering = std::jthread([&] { numbers = numbered_names(state.nodes); });
  else
    numbers = numbered_names(state.nodes);
  // Past the p line, two threads read the two halves; the first half's lines come first, so
  // the constraints keep the file's order and the first error found is the file's first.
  if (const auto middle = second_half(text, start, release)) {
    const auto share = static_cast<double>(text.size() - *middle) / (text.size() - start);
    const auto expected = static_cast<std::uint64_t>(state.arcs_declared * share * 1.05) + 1024;
    ArcRun run;
    {
      std::jthread second([&](std::stop_token cancel) {
        run =
            read_arc_lines(text, *middle, text.size(), state.nodes,
                           std::min<std::uint64_t>(expected, (text.size() - *middle) / 8), cancel);
      });
      start = read_lines(text, start, *middle, state, line_number, release, false);
    }
    auto& constraints = state.network.constraints;
    constraints.insert(constraints.end(), run.constraints.begin(), run.constraints.end());
    line_number += run.lines;
    start = run.stop;
  }
  read_lines(text, start, text.size(), state, line_number, release, false);
  if (!state.has_problem) throw Error("no \"p sp NODES ARCS\" line", place_at(text, text.size()));
  if (state.network.constraints.size() != state.arcs_declared) {
    throw Error("the p line declares " + std::to_string(state.arcs_declared) +
                    " arcs, the file has " + std::to_string(state.network.constraints.size()),
                Place{state.problem_line, 1});
  }
  if (numbering.joinable()) numbering.join();
  name_nodes(state, std::move(numbers));
  return {std::move(state.network), {}, {}};
}

}  // namespace STN_TICKS
}  // namespace stn
