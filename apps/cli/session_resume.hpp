#pragma once
/// What `stn session` in int64 ticks hands to the 128-bit command line when a request needs
/// wider ticks (main.cpp then runs the command again with them): the changes so far, to replay
/// on the network read again, and the request to answer next. It knows no ticks: one object
/// for both widths.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stn_cli {

struct SessionResume {
  std::vector<std::string> history;  ///< the requests that changed the network, in order
  std::string pending;               ///< the request that needs wider ticks
  std::uint64_t line = 0;            ///< its line
  std::string rest;                  ///< the input read after it, not yet answered
};

/// Set by the int64 session before it throws WiderTicksNeeded; taken by the 128-bit one.
inline std::optional<SessionResume> session_resume;

}  // namespace stn_cli
