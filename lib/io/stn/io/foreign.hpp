#pragma once
/// What the readers and writers of other tools' formats (plain text, GraphML, HEATlab, TPN)
/// share: their options, the CSTNU Tool's origin rule, places recorded per constraint, and
/// what a format that holds less than STN JSON leaves out.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "stn/base/error.hpp"
#include "stn/base/tick_width.hpp"
#include "stn/io/choices.hpp"
#include "stn/model/network.hpp"

namespace stn {
inline namespace STN_TICKS {

/// The annotation of a constraint read from a format that has only the contingent mark.
[[nodiscard]] inline Annotation contingent_mark(bool contingent) {
  Annotation annotation;
  annotation.contingent = contingent;
  return annotation;
}

/// `text` without the blanks (spaces, tabs, line breaks) at its ends.
[[nodiscard]] std::string_view trimmed(std::string_view text);

/// The CSTNU Tool's rule: a timepoint named `Z` is the origin and every other timepoint is at
/// or after it (a constraint `Z -> v [0, ∞)` each, labelled so, unless `edges_only`).
/// Nothing without a `Z`.
void apply_z_rule(Network& network, const ForeignOptions& options);
/// Whether constraint `i` is one that rule added: the CSTNU Tool's formats leave it out, as
/// reading them adds it again.
[[nodiscard]] bool made_by_z_rule(const Network& network, std::size_t i);

/// Places recorded while reading a small file: one line per constraint (0: not in the file).
[[nodiscard]] std::shared_ptr<const ConstraintSource> recorded_lines(
    std::string name, std::vector<std::uint64_t> lines);

/// Timepoint names as a foreign file declares them, each once, with its line.
class DeclaredNames {
 public:
  /// Declares `name` (at `place`); a name declared twice is an error naming both lines.
  TimepointId declare(Network& network, const std::string& name, Place place);
  /// The timepoint named `name`, or an error (with a did-you-mean) at `place`.
  [[nodiscard]] static TimepointId find(const Network& network, std::string_view name, Place place);

 private:
  std::unordered_map<std::string, std::uint64_t> lines_;
};

/// The timepoints of events that a file gives by id and by name (TPN, CCTP): an event is named
/// by its name when no other event has that name or id, else by its id.
class EventNames {
 public:
  /// Counts an event's id and name: every event's, before the first declare.
  void count(const std::string& id, const std::string& name);
  /// Records event `id` (at `place`): its timepoint's name. An id declared twice is an error.
  const std::string& declare(const std::string& id, const std::string& name, Place place);
  /// The timepoint name of event `id`: as declared, or the id itself when it was not.
  [[nodiscard]] const std::string& of(const std::string& id) const;

 private:
  std::unordered_map<std::string, std::size_t> uses_;
  std::unordered_map<std::string, std::string> names_;
};

/// Constraint ids as a file gives them (TPN, CCTP), each once.
class ConstraintIds {
 public:
  /// Records `id`, at `place`; an id used twice is an error naming the first one's line.
  void add(const std::string& id, Place place);

 private:
  std::unordered_map<std::string, std::uint64_t> lines_;
};

/// What writing a network in a format that holds less than STN JSON left out or changed, as
/// sentences for the user ("not written (the format cannot hold it): the ids of 3 constraints").
using Dropped = std::vector<std::string>;
/// Adds that `what` is left out.
void left_out(Dropped& dropped, const std::string& what);
/// A network with a timepoint `Z` whose other timepoints are not all at or after it: read
/// back by the CSTNU Tool's rule, it would say more than it does now.
void note_z_rule(const Network& network, Dropped& dropped);

/// What of a network a format holds besides its timepoints and bounds.
struct Holds {
  bool contingent = false;
  bool name = false;
  bool units = false;
  bool ids = false;
  bool labels = false;
  bool z_rule = false;  ///< the CSTNU Tool's rule: its constraints are left out, not dropped
};
/// The annotations (ids, labels, meta), the network's meta and what else `holds` does not
/// say that a format leaves out.
[[nodiscard]] Dropped dropped_annotations(const Network& network, Holds holds);

/// Formats of the CSTNU Tool hold integers: bounds are written as tick counts, and when the
/// network has decimal places, `dropped` says so.
void note_integer_ticks(const Network& network, Dropped& dropped);
/// A format whose origin is the timepoint named `root` (the CSTNU Tool's `Z`, HEATlab's `0`):
/// another origin is noted as dropped.
void note_origin_not(const Network& network, const std::string& root, Dropped& dropped);

}  // namespace STN_TICKS
}  // namespace stn
