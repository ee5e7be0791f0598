#include "stn/report/session.hpp"

#include <algorithm>

#include "stn/algorithms/schedule.hpp"
#include "stn/base/error.hpp"
#include "stn/base/output.hpp"
#include "stn/base/suggest.hpp"
#include "stn/io/json_tree.hpp"
#include "stn/io/json_writer.hpp"
#include "stn/io/writer.hpp"
#include "stn/model/tick_scale.hpp"
#include "stn/report/explain_report.hpp"
#include "stn/report/report.hpp"

namespace stn {
inline namespace STN_TICKS {

namespace {

using Kind = JsonNode::Kind;

/// The deepest request worth reading: requests are flat objects.
constexpr std::size_t kMaxDepth = 8;

constexpr const char* kOps[] = {"hello",  "add",      "remove",  "tighten", "push", "pop",  "bound",
                                "window", "schedule", "explain", "check",   "dump", "stats"};

const JsonNode* member(const JsonNode& request, std::string_view key, Kind kind, bool required) {
  const auto* value = request.member(key);
  if (value == nullptr || (value->kind == Kind::null && !required)) {
    if (required) throw Error("the request has no \"" + std::string(key) + "\"");
    return nullptr;
  }
  if (value->kind != kind) {
    const char* wanted = kind == Kind::string    ? "a string"
                         : kind == Kind::boolean ? "true or false"
                                                 : "an array";
    throw Error("\"" + std::string(key) + "\" must be " + wanted + ", not " + value->what());
  }
  return value;
}

const std::string& text_of(const JsonNode& request, std::string_view key) {
  return member(request, key, Kind::string, true)->text;
}

/// A bound as written: a number, or null for unbounded.
std::optional<Decimal> written_bound(const JsonNode& value) {
  if (value.kind == Kind::null) return std::nullopt;
  if (value.kind != Kind::number)
    throw Error("a bound must be a number or null, not " + std::string(value.what()));
  auto parsed = parse_decimal(value.text);
  if (!parsed.value) throw Error("bound " + value.text + ": " + parsed.error);
  return parsed.value;
}

void refuse_unknown_members(const JsonNode& request,
                            std::initializer_list<std::string_view> known) {
  for (const auto& key : request.keys) {
    if (key == "op" || key == "tag") continue;
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::vector<std::string> names(known.begin(), known.end());
      throw Error("unknown member \"" + key + "\"" + did_you_mean(key, names));
    }
  }
}

/// A member given twice is a mistake that JSON leaves to the reader: refused, not one of the
/// two taken silently. Requests have a handful of members.
void refuse_repeated_members(const JsonNode& request) {
  const auto& keys = request.keys;
  for (auto key = keys.begin(); key != keys.end(); ++key) {
    if (std::find(keys.begin(), key, *key) != key)
      throw Error("member \"" + *key + "\" is given twice");
  }
}

/// The "tag" member's JSON to echo, or empty.
std::string tag_json(const JsonNode& request) {
  const auto* tag = request.member("tag");
  if (tag == nullptr) return {};
  switch (tag->kind) {
    case Kind::string:
      return json_quote(tag->text);
    case Kind::number:
    case Kind::boolean:
      return tag->text;
    case Kind::null:
      return "null";
    default:
      throw Error("\"tag\" must be a string, a number, true, false or null, not " +
                  std::string(tag->what()));
  }
}

/// A JSON document on one line: the writers' line breaks are whitespace between tokens (a
/// string never holds one unescaped).
std::string one_line(const std::string& json) {
  std::string line;
  line.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] != '\n') {
      line += json[i];
      continue;
    }
    while (i + 1 < json.size() && json[i + 1] == ' ') ++i;
    if (i + 1 < json.size() && !line.empty() && line.back() != '[' && line.back() != '{')
      line += ' ';
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

/// The ticks of a bound as written, at the network's scale raised to it first. In int64
/// ticks a number that does not fit them throws WiderTicksNeeded (the session goes on in
/// 128-bit ticks); in 128-bit ticks it is a bad request.
Bound bound_ticks(IncrementalNetwork& network, const std::optional<Decimal>& written, int places) {
  if (!written) return std::nullopt;
  if (const auto why = network.raise_decimals(places)) {
#ifndef STN_WIDE_TICKS
    throw WiderTicksNeeded{};
#else
    throw Error(*why);
#endif
  }
  auto ticks = ticks_at_scale(network.network(), *written);
  if (!ticks.ticks) {
#ifndef STN_WIDE_TICKS
    throw WiderTicksNeeded{};
#else
    throw Error(ticks.why);
#endif
  }
  return *ticks.ticks;
}

/// The "bounds" member [lower, upper] in ticks.
std::pair<Bound, Bound> bounds_of(IncrementalNetwork& network, const JsonNode& request) {
  const auto* bounds = member(request, "bounds", Kind::array, true);
  if (bounds->children.size() != 2)
    throw Error("\"bounds\" must be [lower, upper], not " +
                std::to_string(bounds->children.size()) + " numbers");
  const auto lower = written_bound(bounds->children[0]);
  const auto upper = written_bound(bounds->children[1]);
  const int places = std::max(lower ? lower->places : 0, upper ? upper->places : 0);
  const auto l = bound_ticks(network, lower, places);
  return {l, bound_ticks(network, upper, places)};
}

/// The timepoint named by member `key`, which must exist.
TimepointId existing_timepoint(const IncrementalNetwork& network, const JsonNode& request,
                               std::string_view key) {
  const auto& name = text_of(request, key);
  const auto& timepoints = network.network().timepoints;
  const auto id = timepoints.find(name);
  if (!id)
    throw Error("no timepoint is called " + quote_name(name) + timepoints.did_you_mean(name));
  return *id;
}

/// The live constraint that "id" (or "constraint", a slot) names.
std::uint32_t existing_constraint(const IncrementalNetwork& network, const JsonNode& request) {
  if (const auto* slot = request.member("constraint")) {
    if (request.member("id") != nullptr) throw Error("give \"id\" or \"constraint\", not both");
    const auto parsed = slot->kind == Kind::number ? parse_decimal(slot->text) : DecimalParse{};
    if (!parsed.value || parsed.value->places != 0 || parsed.value->mantissa < 0 ||
        parsed.value->mantissa >= static_cast<Int128>(network.network().constraints.size()) ||
        !network.alive(static_cast<std::uint32_t>(parsed.value->mantissa)))
      throw Error("no constraint is number " + (slot->text.empty() ? slot->what() : slot->text));
    return static_cast<std::uint32_t>(parsed.value->mantissa);
  }
  const auto& id = text_of(request, "id");
  const auto slot = network.find(id);
  if (!slot) throw Error("no constraint has id " + quote_name(id));
  return *slot;
}

/// Why `c` cannot be the contingent link of constraint `slot` (or a new one, UINT32_MAX), or
/// nothing: its bounds, and at most one link ending at each timepoint.
std::optional<std::string> link_problem(const IncrementalNetwork& network, const Constraint& c,
                                        std::uint32_t slot) {
  const auto& net = network.network();
  if (auto why = contingent_link_problem(net, c)) return why;
  for (std::uint32_t other = 0; other < net.constraints.size(); ++other) {
    if (other != slot && network.alive(other) && net.is_contingent(other) &&
        net.constraints[other].to == c.to)
      return "timepoint " + quote_name(net.timepoints.name(c.to)) +
             " already ends contingent link " + net.describe(other) +
             ": a timepoint ends at most one";
  }
  return std::nullopt;
}

std::string conflict_members(const Network& network, const NegativeCycle& cycle) {
  const std::vector<std::string> places(cycle.arcs.size());
  return ", \"consistent\": false, \"sum\": " + network.decimal_text(cycle.sum) +
         ", \"conflict\": " + arcs_json(network, cycle.arcs, places);
}

std::string op_add(IncrementalNetwork& network, const JsonNode& request) {
  refuse_unknown_members(request, {"id", "from", "to", "bounds", "contingent", "label"});
  Annotation annotation;
  if (const auto* id = member(request, "id", Kind::string, false)) annotation.id = id->text;
  if (!annotation.id.empty() && network.find(annotation.id))
    throw Error("id " + quote_name(annotation.id) +
                " is a constraint's already: remove it first, or tighten it");
  if (const auto* label = member(request, "label", Kind::string, false))
    annotation.label = label->text;
  if (const auto* contingent = member(request, "contingent", Kind::boolean, false))
    annotation.contingent = contingent->text == "true";
  const auto& from = text_of(request, "from");
  const auto& to = text_of(request, "to");
  if (from.empty() || to.empty()) throw Error("a timepoint's name cannot be empty");
  const auto [lower, upper] = bounds_of(network, request);
  // Timepoints made for a constraint that is refused go again: the request changes nothing.
  network.push();
  try {
    const Constraint c{network.timepoint(from), network.timepoint(to), lower, upper};
    if (annotation.contingent) {
      if (auto why = link_problem(network, c, UINT32_MAX)) throw Error(*why);
    }
    if (const auto conflict = network.add(c, std::move(annotation))) {
      auto members = conflict_members(network.network(), *conflict);
      network.pop();
      return members;
    }
  } catch (...) {
    network.pop();
    throw;
  }
  network.merge();
  return ", \"consistent\": true";
}

std::string op_tighten(IncrementalNetwork& network, const JsonNode& request) {
  refuse_unknown_members(request, {"id", "constraint", "bounds"});
  const auto slot = existing_constraint(network, request);
  const auto [lower, upper] = bounds_of(network, request);
  auto c = network.network().constraints[slot];
  c.lower = lower, c.upper = upper;
  if (network.network().is_contingent(slot)) {
    if (auto why = link_problem(network, c, slot)) throw Error(*why);
  }
  if (const auto conflict = network.set_bounds(slot, lower, upper))
    return conflict_members(network.network(), *conflict);
  return ", \"consistent\": true";
}

std::string op_window(IncrementalNetwork& network, const JsonNode& request) {
  refuse_unknown_members(request, {"timepoint"});
  const auto v = existing_timepoint(network, request, "timepoint");
  const auto& net = network.network();
  if (net.origin) {
    const auto latest = network.distance(*net.origin, v);
    const auto before = network.distance(v, *net.origin);
    // Joined to the origin: [-d(v, O), d(O, v)]. Otherwise as `stn schedule` says.
    if (latest || before) {
      const Window window{before ? std::optional<Ticks>(negate(*before)) : std::nullopt, latest};
      return ", \"window\": " + window_json(net, window);
    }
  }
  const auto snapshot = network.snapshot();
  const auto graph = distance_graph(snapshot);
  const auto windows = execution_windows({graph, network.potential(), snapshot.origin});
  return ", \"window\": " + window_json(net, windows[v]);
}

std::string op_bound(IncrementalNetwork& network, const JsonNode& request) {
  refuse_unknown_members(request, {"from", "to"});
  const auto a = existing_timepoint(network, request, "from");
  const auto b = existing_timepoint(network, request, "to");
  const auto upper = network.distance(a, b);
  const auto back = network.distance(b, a);
  const Window bounds{back ? std::optional<Ticks>(negate(*back)) : std::nullopt, upper};
  return ", \"bounds\": " + window_json(network.network(), bounds);
}

std::string op_dump(const IncrementalNetwork& network, const JsonNode& request) {
  refuse_unknown_members(request, {"format"});
  auto format = FileFormat::json;
  if (const auto* name = member(request, "format", Kind::string, false)) {
    std::vector<std::string> names;
    format = FileFormat::automatic;
    for (const auto& f : network_formats()) {
      names.emplace_back(f.name);
      if (name->text == f.name) format = f.format;
    }
    if (format == FileFormat::automatic)
      throw Error("unknown format " + quote_name(name->text) + did_you_mean(name->text, names));
  }
  std::string text;
  Output out(&text);
  const auto dropped = write_network(out, network.snapshot(), format);
  out.commit();
  std::string members = format == FileFormat::json ? ", \"network\": " + one_line(text)
                                                   : ", \"text\": " + json_quote(text);
  if (!dropped.empty()) {
    auto notes = JsonBuilder::array();
    for (const auto& note : dropped) notes.item(json_quote(note));
    members += ", \"notes\": " + notes.text();
  }
  return members;
}

std::string op_stats(const IncrementalNetwork& network) {
  const auto& counters = network.counters();
  return ", \"timepoints\": " + std::to_string(network.network().timepoints.size()) +
         ", \"constraints\": " + std::to_string(network.constraint_count()) +
         ", \"arcs\": " + std::to_string(network.arc_count()) +
         ", \"depth\": " + std::to_string(network.depth()) +
         ", \"adds\": " + std::to_string(counters.adds) +
         ", \"conflicts\": " + std::to_string(counters.conflicts) +
         ", \"moved\": " + std::to_string(counters.moved) +
         ", \"trail\": " + std::to_string(network.trail_size());
}

/// A whole answer of the library (explain's, check's) as a member, on one line.
std::string answer_member(std::string_view key, const Answer& answer) {
  auto report = answer.report;
  while (!report.empty() && report.back() == '\n') report.pop_back();
  return ", \"" + std::string(key) + "\": " + one_line(report);
}

}  // namespace

Session::Session(Network network, std::vector<Ticks> potential)
    : network_(std::move(network), std::move(potential)) {}

std::string Session::run(const JsonNode& request, std::string_view text) {
  const auto& op = text_of(request, "op");
  last_op_ = op;
  const auto changed = [&](std::string members) {
#ifndef STN_WIDE_TICKS
    history_.emplace_back(text);
#else
    (void)text;  // a 128-bit session has no wider one to go on in
#endif
    return members;
  };
  if (op == "add") return changed(op_add(network_, request));
  if (op == "tighten") return changed(op_tighten(network_, request));
  if (op == "remove") {
    refuse_unknown_members(request, {"id", "constraint"});
    network_.remove(existing_constraint(network_, request));
    return changed("");
  }
  if (op == "push" || op == "pop") {
    refuse_unknown_members(request, {});
    if (op == "push") {
      network_.push();
    } else if (!network_.pop()) {
      throw Error("pop without a push to return to");
    }
    return changed(", \"depth\": " + std::to_string(network_.depth()));
  }
  if (op == "bound") return op_bound(network_, request);
  if (op == "window") return op_window(network_, request);
  if (op == "schedule") {
    refuse_unknown_members(request, {});
    const auto& net = network_.network();
    return ", \"schedule\": " +
           schedule_object(net, schedule_from_potentials(network_.potential(), net.origin));
  }
  if (op == "explain") {
    refuse_unknown_members(request, {"from", "to"});
    ExplainQuestion question;
    if (const auto* from = member(request, "from", Kind::string, false)) question.from = from->text;
    if (const auto* to = member(request, "to", Kind::string, false)) {
      if (!question.from) throw Error("\"to\" needs a \"from\"");
      question.to = to->text;
    }
    question.json = true;
    return answer_member("explain", explain_answer(network_.snapshot(), question));
  }
  if (op == "check") {
    refuse_unknown_members(request, {});
    CheckQuestion question;
    question.json = true;
    return answer_member("check", check_answer(network_.snapshot(), question));
  }
  if (op == "dump") return op_dump(network_, request);
  if (op == "stats") {
    refuse_unknown_members(request, {});
    return op_stats(network_);
  }
  if (op == "hello") {
    refuse_unknown_members(request, {});
    return ", \"protocol\": " + std::to_string(kSessionProtocol) +
           ", \"timepoints\": " + std::to_string(network_.network().timepoints.size()) +
           ", \"constraints\": " + std::to_string(network_.constraint_count());
  }
  const std::vector<std::string> ops(std::begin(kOps), std::end(kOps));
  throw Error("unknown op " + quote_name(op) + did_you_mean(op, ops));
}

std::string Session::answer(std::string_view request, std::uint64_t line) {
  std::string tag;
  last_op_.clear();
  try {
    JsonNode root;
    if (!parse_flat_json_tree(request, root))
      root = parse_json_tree(request, 0, request.size(), kMaxDepth);
    if (root.kind != Kind::object)
      throw Error(std::string("a request is a JSON object, not ") + root.what());
    tag = tag_json(root);
    refuse_repeated_members(root);
    auto members = run(root, request);
    return "{\"ok\": true" + members + (tag.empty() ? "" : ", \"tag\": " + tag) + "}";
  } catch (const Error& e) {
    return refusal(e.message(), line, e.place().column, tag);
  }
}

std::string Session::refusal(std::string_view message, std::uint64_t line, std::uint64_t column,
                             std::string_view tag) {
  auto object = JsonBuilder::object();
  object.raw("ok", "false").string("error", message).raw("line", std::to_string(line));
  if (column != 0) object.raw("column", std::to_string(column));
  if (!tag.empty()) object.raw("tag", tag);
  return object.text();
}

OpenedSession open_session(Network network, bool json) {
  for (std::size_t c = 0; c < network.constraints.size(); ++c) {
    if (network.is_wait(c))
      throw Error("constraint " + network.describe(c) +
                  " is a wait of a dispatchable form: a session takes a plan (its constraints and "
                  "contingent links), not the form `stn minimize` writes for an STNU");
  }
  const auto graph = distance_graph(network);
  auto result = check_network(network, graph);
  if (!result.consistent()) {
    const std::vector<Ticks> none;
    return {std::nullopt,
            {1, json ? consistency_json(network, graph, result, none)
                     : consistency_text(network, graph, result, none)}};
  }
  return {Session(std::move(network), std::move(result.potential)), {}};
}

}  // namespace STN_TICKS
}  // namespace stn
