#pragma once
/// What the Python module asks of the library, the same in both tick widths (bridge.cpp is
/// compiled once per width, module.cpp once): a network behind a handle, and each command's
/// answer as the JSON text that `stn COMMAND --format json` prints, with its exit status.
/// Choices arrive as the command line spells them, checked by the Python layer first.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace stn_python {

/// An answer: 0 yes, 1 no (the evidence in `json`, as the command line prints it).
struct Reply {
  int status = 0;
  std::string json;
};

struct Simulate {
  std::string pick = "earliest";
  std::string nature = "random";
  std::uint64_t seed = 1;
  unsigned threads = 0;
  int decimals = 3;  ///< the places of the executive's picks, as dispatch's --decimals
};

class Handle;

/// An executive running a network online (dispatch --observe): each call answers as one of
/// dispatch's JSON trace lines.
class Execution {
 public:
  virtual ~Execution() = default;
  /// The enabled events (one member per rigid unit), by name.
  [[nodiscard]] virtual std::vector<std::string> enabled() const = 0;
  /// The event's window from now on, as JSON [earliest, latest].
  [[nodiscard]] virtual std::string window(const std::string& event) const = 0;
  /// The step the executive would take next, as JSON {"event", "time", "window"}, or "null".
  [[nodiscard]] virtual std::string next() const = 0;
  /// Runs (or, `observed`, takes as reported) `event` at `time` (a decimal): 0 and the trace
  /// line of the step, or 1 and the line of the refusal (the state unchanged).
  [[nodiscard]] virtual Reply execute(const std::string& event, const std::string& time,
                                      bool observed) = 0;
  [[nodiscard]] virtual bool done() const = 0;
  /// Every event's time so far, as a JSON object (null: not yet).
  [[nodiscard]] virtual std::string schedule() const = 0;
};

/// An incremental network (`stn session`): each request a JSON line, each answer one.
class SessionEngine {
 public:
  virtual ~SessionEngine() = default;
  /// The answer to `request` (`line` counts from 1). Throws stn::WiderTicksNeeded in int64
  /// ticks when a number of it needs wider ones: replaying history() on a 128-bit session of
  /// the same network makes the same state.
  [[nodiscard]] virtual std::string answer(const std::string& request, std::uint64_t line) = 0;
  [[nodiscard]] virtual const std::vector<std::string>& history() const = 0;
  [[nodiscard]] virtual unsigned tick_bits() const = 0;
};

/// A network read or built, with what the reader said.
struct Read {
  std::unique_ptr<Handle> network;
  std::vector<std::string> warnings;  ///< located, as the command line prints them
  std::vector<std::string> notes;
};

/// A network in one tick width. Every method releases nothing itself: module.cpp releases
/// the GIL around each call.
class Handle {
 public:
  virtual ~Handle() = default;
  [[nodiscard]] virtual unsigned tick_bits() const = 0;
  [[nodiscard]] virtual std::size_t timepoint_count() const = 0;
  [[nodiscard]] virtual std::size_t constraint_count() const = 0;
  /// `convert --to FORMAT`: the text, and what the format could not hold.
  [[nodiscard]] virtual std::string dumps(const std::string& format,
                                          std::vector<std::string>& dropped) const = 0;
  /// `check --format json`.
  [[nodiscard]] virtual Reply check(const std::string& controllability,
                                    const std::string& algorithm, bool witness) const = 0;
  /// `apsp --format json`: the minimal network; when inconsistent, check's answer.
  [[nodiscard]] virtual Reply apsp(const std::string& algorithm, unsigned threads) const = 0;
  /// `minimize`: the dispatchable network (in `form`); when there is none, the reason.
  [[nodiscard]] virtual Reply minimize(const std::string& algorithm, unsigned threads,
                                       std::unique_ptr<Handle>& form) const = 0;
  /// `explain --format json [A [B]]` (`from` empty: none; `to` empty: A's window).
  [[nodiscard]] virtual Reply explain(const std::string& from, const std::string& to, bool all,
                                      std::size_t limit) const = 0;
  /// `schedule --format json`.
  [[nodiscard]] virtual Reply schedule(const std::string& policy, const std::string& pick,
                                       std::uint64_t seed, unsigned threads) const = 0;
  /// An executive for the network (an STNU's dispatchable form, made first), picking times
  /// by `pick`; status 1 and check's answer when there is none.
  [[nodiscard]] virtual Reply execution(const std::string& pick, std::uint64_t seed,
                                        unsigned threads, int decimals,
                                        std::unique_ptr<Execution>& executive) const = 0;
  /// A session starting from the network; status 1 and check's answer when it is
  /// inconsistent.
  [[nodiscard]] virtual Reply session(std::unique_ptr<SessionEngine>& session) const = 0;
  /// `dispatch --simulate --format json`: the trace's lines, then (status 0) the times.
  [[nodiscard]] virtual Reply simulate(const Simulate& options,
                                       std::vector<std::string>& trace) const = 0;
};

/// Each width's entry points: a file, a text, or a generated network. The int64 ones throw
/// stn::WiderTicksNeeded when the input needs 128-bit ticks.
struct Width {
  Read (*read_file)(const std::string& path, const std::string& format, bool edges_only,
                    bool keep_derived);
  /// `placed`: answers say where each constraint is written (false for a network built in
  /// code, whose text the user never saw).
  Read (*read_text)(const std::string& name, std::string text, const std::string& format,
                    bool edges_only, bool keep_derived, bool placed);
  std::unique_ptr<Handle> (*generate)(const std::string& family, std::uint32_t timepoints,
                                      std::uint64_t constraints, std::uint32_t width,
                                      std::uint32_t length, std::uint32_t inconsistent,
                                      bool keep_order, int controllable, std::uint64_t seed);
};

namespace ticks64 {
extern const Width width;
}  // namespace ticks64
namespace ticks128 {
extern const Width width;
}  // namespace ticks128

}  // namespace stn_python
