#pragma once
// The little JSON the commands print: escaped strings and string lists.

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace octamp::app {

/// `s` escaped for a JSON string literal.
inline std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          std::ostringstream u;
          u << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c);
          o += u.str();
        } else {
          o += c;
        }
    }
  }
  return o;
}

/// ["a", "b", ...] with every element escaped.
inline std::string json_list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + json_escape(v[i]) + "\"";
  return s + "]";
}

}  // namespace octamp::app
