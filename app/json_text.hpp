#pragma once
// The little JSON the commands print: escaped strings and string lists.

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "core/execution/json_text.hpp"

namespace octamp::app {

using execution::json_escape;

/// ["a", "b", ...] with every element escaped.
inline std::string json_list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + json_escape(v[i]) + "\"";
  return s + "]";
}

}  // namespace octamp::app
