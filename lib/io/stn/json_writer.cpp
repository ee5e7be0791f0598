#include "stn/json_writer.hpp"

#include <algorithm>
#include <cstdio>

namespace stn {
inline namespace STN_TICKS {

void append_quoted(std::string& out, std::string_view text) {
  const auto needs_escape = [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return c < 0x20 || c == '"' || c == '\\';
  };
  out += '"';
  while (true) {
    // Names rarely need escapes: the plain run up to the next one goes in at once.
    const auto plain = static_cast<std::size_t>(
        std::find_if(text.begin(), text.end(), needs_escape) - text.begin());
    out.append(text.data(), plain);
    if (plain == text.size()) break;
    switch (const auto c = static_cast<unsigned char>(text[plain])) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default: {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out += buf;
      }
    }
    text.remove_prefix(plain + 1);
  }
  out += '"';
}

void JsonBuilder::separate() {
  if (!empty()) text_ += ", ";
}

JsonBuilder& JsonBuilder::raw(std::string_view key, std::string_view json) {
  separate();
  append_quoted(text_, key);
  text_ += ": ";
  text_ += json;
  return *this;
}

JsonBuilder& JsonBuilder::string(std::string_view key, std::string_view value) {
  return raw(key, json_quote(value));
}

JsonBuilder& JsonBuilder::item(std::string_view json) {
  separate();
  text_ += json;
  return *this;
}

std::string json_quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  append_quoted(out, text);
  return out;
}

std::string json_bound(const Network& network, std::optional<Ticks> bound) {
  std::string out;
  append_json_bound(out, network, bound);
  return out;
}

void append_json_bound(std::string& out, const Network& network, std::optional<Ticks> bound) {
  if (bound)
    append_ticks(out, *bound, network.decimals);
  else
    out += "null";
}

JsonNetworkWriter::JsonNetworkWriter(Output& out, const Network& header)
    : out_(out), header_(header) {
  out_ << "{\n  \"stn\": 1";
  if (!header.name.empty()) out_ << ",\n  \"name\": " << json_quote(header.name);
  if (!header.units.empty()) out_ << ",\n  \"units\": " << json_quote(header.units);
  if (header.origin)
    out_ << ",\n  \"origin\": " << json_quote(header.timepoints.name(*header.origin));
  if (header.dispatchable) out_ << ",\n  \"form\": \"dispatchable\"";
  out_ << ",\n  \"timepoints\": [";
  for (TimepointId v = 0; v < header.timepoints.size(); ++v) {
    out_ << (v == 0 ? "" : ", ") << json_quote(header.timepoints.name(v));
  }
  out_ << "],\n  \"constraints\": [";
}

void JsonNetworkWriter::append_constraint(std::string& text, const Network& header,
                                          const Constraint& c, const Annotation* annotation) {
  text += '{';
  if (annotation != nullptr && !annotation->id.empty()) {
    text += "\"id\": ";
    append_quoted(text, annotation->id);
    text += ", ";
  }
  text += "\"from\": ";
  append_quoted(text, header.timepoints.name(c.from));
  text += ", \"to\": ";
  append_quoted(text, header.timepoints.name(c.to));
  text += ", \"bounds\": [";
  append_json_bound(text, header, c.lower);
  text += ", ";
  append_json_bound(text, header, c.upper);
  text += ']';
  if (annotation != nullptr && !annotation->label.empty()) {
    text += ", \"label\": ";
    append_quoted(text, annotation->label);
  }
  if (annotation != nullptr && annotation->contingent) text += ", \"contingent\": true";
  if (annotation != nullptr && !annotation->wait.empty()) {
    text += ", \"wait\": ";
    append_quoted(text, annotation->wait);
  }
  if (annotation != nullptr && !annotation->meta.empty()) text += ", \"meta\": " + annotation->meta;
  text += '}';
}

void JsonNetworkWriter::constraint(const Constraint& c, const Annotation* annotation) {
  line_ = kSeparator;
  append_constraint(line_, header_, c, annotation);
  constraints(line_);
}

void JsonNetworkWriter::constraints(std::string_view formatted) {
  if (formatted.empty()) return;
  if (first_) formatted.remove_prefix(1), first_ = false;  // no comma before the first
  out_ << formatted;
}

void JsonNetworkWriter::finish() {
  out_ << (first_ ? "]" : "\n  ]");
  if (!header_.meta.empty()) out_ << ",\n  \"meta\": " << header_.meta;
  out_ << "\n}\n";
}

void write_json(Output& out, const Network& network) {
  JsonNetworkWriter writer(out, network);
  for (std::size_t i = 0; i < network.constraints.size(); ++i) {
    writer.constraint(network.constraints[i], network.annotation(i));
  }
  writer.finish();
}

}  // namespace STN_TICKS
}  // namespace stn
