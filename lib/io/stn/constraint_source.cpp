#include "stn/constraint_source.hpp"

#include <algorithm>
#include <string_view>

namespace stn {
inline namespace STN_TICKS {

namespace {

/// A scanner over JSON text that the reader has accepted: it only skips, never checks.
class JsonSkipper {
 public:
  JsonSkipper(std::string_view text, std::size_t start) : text_(text), pos_(start) {}

  [[nodiscard]] bool done() const { return pos_ >= text_.size(); }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] char peek() const { return done() ? '\0' : text_[pos_]; }
  void skip_space() {
    while (!done() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) ++pos_;
  }
  /// Skips `c` (after white space) when it is next.
  bool take(char c) {
    skip_space();
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  /// A string's raw text (escapes left as written), past its closing quote.
  std::string_view string() {
    const auto start = ++pos_;
    while (!done() && peek() != '"') pos_ += peek() == '\\' ? 2 : 1;
    pos_ = std::min(pos_, text_.size());
    const auto raw = text_.substr(start, pos_ - start);
    if (!done()) ++pos_;
    return raw;
  }
  /// One value of any kind.
  void value() {
    skip_space();
    if (peek() == '"') return void(string());
    if (peek() != '{' && peek() != '[') {
      while (!done() && std::string_view(",}] \t\r\n").find(peek()) == std::string_view::npos)
        ++pos_;
      return;
    }
    int depth = 0;
    do {
      const char c = peek();
      if (c == '"') {
        string();
        continue;
      }
      depth += (c == '{' || c == '[') ? 1 : (c == '}' || c == ']') ? -1 : 0;
      ++pos_;
    } while (depth > 0 && !done());
  }

 private:
  std::string_view text_;
  std::size_t pos_;
};

class FileSource final : public ConstraintSource {
 public:
  FileSource(const Input& input, FileFormat format) : input_(input.kept()), format_(format) {}

  std::vector<std::string> where(std::span<const std::uint32_t> constraints) const override {
    const auto input = input_.reread();
    const auto text = input.text();
    const auto offsets =
        format_ == FileFormat::json ? json_constraint_offsets(text) : dimacs_arc_offsets(text);
    // Places are counted in increasing order of offset: each byte once.
    std::vector<std::size_t> order(constraints.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return constraints[a] < constraints[b]; });
    std::vector<std::string> found(constraints.size());
    PlaceCounter counter(text);
    for (const auto i : order) {
      if (constraints[i] >= offsets.size()) continue;
      found[i] = input.name() + ":" + std::to_string(counter.at(offsets[constraints[i]]).line);
    }
    return found;
  }

 private:
  Input input_;
  FileFormat format_;
};

}  // namespace

std::vector<std::size_t> json_constraint_offsets(std::string_view text) {
  std::vector<std::size_t> offsets;
  JsonSkipper json(text, byte_order_mark(text));
  if (!json.take('{')) return offsets;
  for (json.skip_space(); json.peek() == '"'; json.skip_space()) {
    const auto key = json.string();
    json.take(':');
    if (key == "constraints" && json.take('[')) {
      for (json.skip_space(); json.peek() != ']' && !json.done(); json.skip_space()) {
        const auto start = json.pos();
        offsets.push_back(start);
        json.value();
        // Not JSON the reader accepted: stop rather than stand still.
        if (!json.take(',') && json.pos() == start) return offsets;
      }
      json.take(']');
    } else {
      json.value();
    }
    json.take(',');
  }
  return offsets;
}

std::vector<std::size_t> dimacs_arc_offsets(std::string_view text) {
  std::vector<std::size_t> offsets;
  for (std::size_t start = 0; start < text.size();) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    auto first = start;
    while (first < end && (text[first] == ' ' || text[first] == '\t')) ++first;
    if (first + 1 < end && text[first] == 'a' &&
        (text[first + 1] == ' ' || text[first + 1] == '\t'))
      offsets.push_back(start);
    start = end + 1;
  }
  return offsets;
}

std::shared_ptr<const ConstraintSource> constraint_source(const Input& input, FileFormat format) {
  constexpr std::size_t kKeptText = std::size_t{64} << 20;
  if (format != FileFormat::json && format != FileFormat::dimacs) return nullptr;
  if (!input.mapped() && input.text().size() > kKeptText) return nullptr;
  return std::make_shared<FileSource>(input, format);
}

}  // namespace STN_TICKS
}  // namespace stn
