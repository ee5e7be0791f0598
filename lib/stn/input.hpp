#pragma once
/// An input text, read from a file (memory-mapped) or standard input, with places in it.

#include <memory>
#include <string>
#include <string_view>

#include "stn/error.hpp"

namespace stn {

/// The bytes of one input; `name` is the path, or `<stdin>`.
class Input {
 public:
  /// Reads `path`, or standard input when it is "-" or empty. Throws stn::Error when unreadable.
  static Input open(const std::string& path);
  /// An input held in memory (tests, compiled plans).
  static Input from_text(std::string name, std::string text);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::string_view text() const { return text_; }

 private:
  std::string name_;
  std::string_view text_;
  std::shared_ptr<const void> storage_;  // owns the bytes behind text_
};

/// Line and column (from 1, in bytes) of `offset` in `text`.
[[nodiscard]] Place place_at(std::string_view text, std::size_t offset);

}  // namespace stn
