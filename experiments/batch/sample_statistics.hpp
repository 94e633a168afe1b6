#pragma once
// Mean and sample standard deviation, as the batch figures and tables report them.

#include <cmath>
#include <vector>

namespace octamp::experiments {

/// Mean and sample standard deviation (n - 1; 0 for fewer than two values).
struct MeanStd {
  double mean = 0.0;
  double sd = 0.0;
};

[[nodiscard]] inline MeanStd mean_std(const std::vector<double>& v) {
  MeanStd r;
  if (v.empty()) return r;
  for (const double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() < 2) return r;
  double ss = 0.0;
  for (const double x : v) ss += (x - r.mean) * (x - r.mean);
  r.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return r;
}

}  // namespace octamp::experiments
