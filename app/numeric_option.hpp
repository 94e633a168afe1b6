#pragma once
// A range check for floating-point options that also refuses NaN: CLI11's Range compares with
// < and >, which NaN passes, and CLI11 reads "nan" and "inf" as numbers.

#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace octamp::app {

/// Accepts a finite number in [lo, hi]; names the range otherwise.
[[nodiscard]] inline CLI::Validator finite_range(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  return CLI::Validator(
      [lo, hi, text = range.str()](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v) || !std::isfinite(v) || !(v >= lo && v <= hi))
          return "'" + input + "' is not a finite number in " + text;
        return {};
      },
      "NUMBER in " + range.str());
}

}  // namespace octamp::app
