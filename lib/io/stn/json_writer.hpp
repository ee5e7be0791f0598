#pragma once
/// STN JSON v1 writer: keys in a stable order, one constraint per line, streamed.

#include <optional>
#include <string>
#include <string_view>

#include "stn/network.hpp"
#include "stn/output.hpp"

namespace stn {

/// `text` as a JSON string literal, quotes included.
[[nodiscard]] std::string json_quote(std::string_view text);
/// The same, appended to `out`.
void append_quoted(std::string& out, std::string_view text);

/// A bound in file units as JSON: the number, or `null` when absent.
[[nodiscard]] std::string json_bound(const Network& network, std::optional<Ticks> bound);
/// The same, appended to `out`.
void append_json_bound(std::string& out, const Network& network, std::optional<Ticks> bound);

/// Streams an STN JSON document whose header (name, units, origin, timepoints, meta) is that
/// of `header`; constraints are added one at a time. The output is complete after finish().
class JsonNetworkWriter {
 public:
  JsonNetworkWriter(Output& out, const Network& header);
  JsonNetworkWriter(const JsonNetworkWriter&) = delete;
  JsonNetworkWriter& operator=(const JsonNetworkWriter&) = delete;
  ~JsonNetworkWriter() = default;

  void constraint(const Constraint& c, const Annotation* annotation);
  void finish();

 private:
  Output& out_;
  const Network& header_;
  bool first_ = true;
  std::string line_;
};

/// Writes `network` whole.
void write_json(Output& out, const Network& network);

}  // namespace stn
