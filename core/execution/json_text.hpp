#pragma once
// The little JSON octamp prints: escaped string literals. Header-only, so the planner-only
// `octamp` executable uses it without linking octamp::core.

#include <cstdio>
#include <string>

namespace octamp::execution {

/// `text` escaped for the inside of a JSON string literal.
[[nodiscard]] inline std::string json_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += esc;
        } else {
          out += c;
        }
    }
  }
  return out;
}

/// JSON string literal of `text`, quotes included.
[[nodiscard]] inline std::string json_string(const std::string& text) { return "\"" + json_escape(text) + "\""; }

}  // namespace octamp::execution
