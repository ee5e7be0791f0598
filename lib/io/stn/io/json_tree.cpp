#include "stn/io/json_tree.hpp"

#include <nlohmann/json.hpp>
#include <optional>

#include "stn/base/error.hpp"
#include "stn/base/input.hpp"
#include "stn/io/json_cursor.hpp"

namespace stn {
inline namespace STN_TICKS {

const JsonNode* JsonNode::member(std::string_view key) const {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key) return &children[i];
  }
  return nullptr;
}

const char* JsonNode::what() const {
  switch (kind) {
    case Kind::null:
      return "null";
    case Kind::boolean:
      return "a boolean";
    case Kind::number:
      return "a number";
    case Kind::string:
      return "a string";
    case Kind::array:
      return "an array";
    case Kind::object:
      return "an object";
  }
  return "a value";
}

namespace {

class TreeBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  TreeBuilder(std::string_view whole, std::size_t base, std::size_t max_depth)
      : whole_(whole), cursor_(whole.data() + base), max_depth_(max_depth) {}
  const char** cursor() { return &cursor_; }
  JsonNode take() { return std::move(root_); }

  bool null() override { return leaf(JsonNode::Kind::null, "null", read() - 4); }
  bool boolean(bool b) override {
    return leaf(JsonNode::Kind::boolean, b ? "true" : "false", read() - (b ? 4 : 5));
  }
  bool number_integer(number_integer_t v) override { return number(std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return number(std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return number(s); }
  bool string(string_t& s) override {
    return leaf(JsonNode::Kind::string, s, json_string_start(whole_, read()));
  }
  bool binary(binary_t&) override { return leaf(JsonNode::Kind::null, "", read()); }
  bool start_object(std::size_t) override { return open(JsonNode::Kind::object); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(JsonNode::Kind::array); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    stack_.back()->keys.push_back(k);
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    std::string message = ex.what();
    if (const auto colon = message.find(": "); colon != std::string::npos)
      message.erase(0, colon + 2);
    throw Error("JSON " + message, place_at(whole_, base() + (position > 0 ? position - 1 : 0)));
  }

 private:
  std::size_t read() const { return static_cast<std::size_t>(cursor_ - whole_.data()); }
  std::size_t base() const { return base_; }
  bool number(const std::string& text) {
    return leaf(JsonNode::Kind::number, text, json_number_start(whole_, read()));
  }
  JsonNode& place_new() {
    if (stack_.empty()) return root_;
    auto& parent = *stack_.back();
    parent.children.emplace_back();
    return parent.children.back();
  }
  bool leaf(JsonNode::Kind kind, std::string text, std::size_t offset) {
    auto& node = place_new();
    node.kind = kind;
    node.text = std::move(text);
    node.offset = offset;
    return true;
  }
  bool open(JsonNode::Kind kind) {
    if (stack_.size() >= max_depth_)
      throw Error("nested deeper than " + std::to_string(max_depth_) + " levels",
                  place_at(whole_, read() - 1));
    auto& node = place_new();
    node.kind = kind;
    node.offset = read() - 1;
    stack_.push_back(
        &node);  // children vectors only grow at the top of the stack: pointers stay valid
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::string_view whole_;
  const char* cursor_;
  std::size_t base_ = static_cast<std::size_t>(cursor_ - whole_.data());
  std::size_t max_depth_;
  JsonNode root_;
  std::vector<JsonNode*> stack_;
};

}  // namespace

JsonNode parse_json_tree(std::string_view whole, std::size_t offset, std::size_t length,
                         std::size_t max_depth) {
  TreeBuilder builder(whole, offset, max_depth);
  const TrackingIterator first(whole.data() + offset, builder.cursor());
  const TrackingIterator last(whole.data() + offset + length, builder.cursor());
  nlohmann::json::sax_parse(first, last, &builder);
  return builder.take();
}

namespace {

/// parse_flat_json_tree's reader: every method reads one token at `at_` and returns false for
/// anything outside its language, leaving the rest to the general parser.
class FlatReader {
 public:
  explicit FlatReader(std::string_view text) : text_(text) {}

  bool object(JsonNode& node) {
    skip();
    if (!take('{')) return false;
    node.kind = JsonNode::Kind::object;
    node.text.clear();
    node.offset = at_ - 1;
    const auto members = list('}', [&](std::size_t k) {
      if (k == node.keys.size()) node.keys.emplace_back();
      if (k == node.children.size()) node.children.emplace_back();
      if (!string(node.keys[k])) return false;
      skip();
      if (!take(':')) return false;
      skip();
      return value(node.children[k], true);
    });
    if (!members) return false;
    node.keys.resize(*members);
    node.children.resize(*members);
    skip();
    return at_ == text_.size();
  }

 private:
  /// Items separated by commas up to `close`, each read by `item(k)` (k from 0): how many, or
  /// nothing when one is not read or `close` is missing.
  template <typename Item>
  std::optional<std::size_t> list(char close, Item item) {
    std::size_t count = 0;
    skip();
    if (take(close)) return count;
    do {
      skip();
      if (!item(count)) return std::nullopt;
      ++count;
      skip();
    } while (take(','));
    if (!take(close)) return std::nullopt;
    return count;
  }

  /// A member's value; an array (of scalars) only when `nested` is allowed.
  bool value(JsonNode& node, bool nested) {
    node.offset = at_;
    node.keys.clear();
    if (at_ == text_.size()) return false;
    const char c = text_[at_];
    if (c == '"') {
      node.kind = JsonNode::Kind::string;
      node.children.clear();
      return string(node.text);
    }
    if (c == '[') {
      if (!nested) return false;
      ++at_;
      node.kind = JsonNode::Kind::array;
      node.text.clear();
      const auto items = list(']', [&](std::size_t k) {
        if (k == node.children.size()) node.children.emplace_back();
        return value(node.children[k], false);
      });
      if (!items) return false;
      node.children.resize(*items);
      return true;
    }
    node.children.clear();
    for (const auto& [word, kind] : {std::pair{std::string_view("true"), JsonNode::Kind::boolean},
                                     {"false", JsonNode::Kind::boolean},
                                     {"null", JsonNode::Kind::null}}) {
      if (text_.substr(at_, word.size()) == word) {
        at_ += word.size();
        node.kind = kind;
        node.text = word;
        return at_ == text_.size() || !is_word(text_[at_]);
      }
    }
    node.kind = JsonNode::Kind::number;
    return number(node.text);
  }

  /// A string of printable ASCII without escapes, its value into `out`.
  bool string(std::string& out) {
    if (!take('"')) return false;
    const auto start = at_;
    while (at_ < text_.size() && text_[at_] != '"') {
      const auto c = static_cast<unsigned char>(text_[at_]);
      if (c < 0x20 || c > 0x7e || c == '\\') return false;
      ++at_;
    }
    if (at_ == text_.size()) return false;
    out.assign(text_.substr(start, at_ - start));
    ++at_;
    return true;
  }

  /// -?(0|[1-9][0-9]*)(.[0-9]+)? as written. Not "-0", which the general parser writes as 0,
  /// nor exponents.
  bool number(std::string& out) {
    const auto start = at_;
    take('-');
    const auto digits = at_;
    while (at_ < text_.size() && is_digit(text_[at_])) ++at_;
    if (at_ == digits || (text_[digits] == '0' && at_ - digits > 1)) return false;
    if (take('.')) {
      const auto fraction = at_;
      while (at_ < text_.size() && is_digit(text_[at_])) ++at_;
      if (at_ == fraction) return false;
    } else if (text_[start] == '-' && text_[digits] == '0') {
      return false;
    }
    if (at_ < text_.size() && is_word(text_[at_])) return false;  // 1e5, 12abc
    out.assign(text_.substr(start, at_ - start));
    return true;
  }

  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_word(char c) {
    return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '.' ||
           c == '-' || c == '+';
  }
  void skip() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t')) ++at_;
  }
  bool take(char c) {
    if (at_ == text_.size() || text_[at_] != c) return false;
    ++at_;
    return true;
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

}  // namespace

bool parse_flat_json_tree(std::string_view text, JsonNode& out) {
  return FlatReader(text).object(out);
}

}  // namespace STN_TICKS
}  // namespace stn
