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

/// Places of many offsets in one text: asked in increasing order, each byte is counted once.
class PlaceCounter {
 public:
  explicit PlaceCounter(std::string_view text) : text_(text) {}
  [[nodiscard]] Place at(std::size_t offset);

 private:
  std::string_view text_;
  std::size_t counted_ = 0;     // text_[0, counted_) is counted
  std::uint64_t line_ = 1;      // the line at counted_
  std::size_t line_start_ = 0;  // where that line starts
};

}  // namespace stn
