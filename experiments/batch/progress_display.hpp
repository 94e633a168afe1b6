#pragma once
// A running batch's progress, read from the runs' problems.csv as they grow: one rewritten
// line on a terminal, plain lines (every twentieth of the problems) into a file or pipe.

#include <chrono>
#include <cstdint>
#include <vector>

#include "experiments/batch/batch_folder.hpp"

namespace octamp::experiments {

/// Polled by the parent while the runs' processes work.
class ProgressDisplay {
 public:
  /// `total`: the problems of every run of `batches` together.
  ProgressDisplay(std::vector<BatchFolder> batches, int total);

  /// Reads the tables that grew since the last call and prints when the count changed.
  void update();
  /// Ends the terminal line.
  void close();

 private:
  // what a run's problems.csv held when last read
  struct RunCount {
    std::uintmax_t bytes = 0;
    int problems = 0;
    int failures = 0;
  };
  std::vector<BatchFolder> batches_;
  int total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::vector<RunCount> counts_;
  int first_ = -1;
  int last_ = -1;
  int printed_ = 0;
};

}  // namespace octamp::experiments
