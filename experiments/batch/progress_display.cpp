#include "experiments/batch/progress_display.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "experiments/batch/csv_table.hpp"

namespace octamp::experiments {

namespace fs = std::filesystem;

ProgressDisplay::ProgressDisplay(std::vector<BatchFolder> batches, int total)
    : batches_(std::move(batches)), total_(total), tty_(::isatty(1) != 0), start_(std::chrono::steady_clock::now()) {}

void ProgressDisplay::update() {
  int done = 0, failures = 0;
  std::size_t k = 0;
  for (const auto& b : batches_)
    for (const int r : b.runs()) {
      if (counts_.size() <= k) counts_.resize(k + 1);
      RunCount& c = counts_[k++];
      const fs::path p = b.run_dir(r) / "problems.csv";
      std::error_code ec;
      const auto size = fs::file_size(p, ec);
      if (!ec && size != c.bytes) {
        // read again only when the run appended a row since the last poll
        try {
          const CsvTable t = read_csv(p.string(), true);
          const std::size_t f = t.column("failures");
          c = {size, static_cast<int>(t.rows.size()), 0};
          for (std::size_t i = 0; i < t.rows.size(); ++i) c.failures += static_cast<int>(t.integer(i, f));
        } catch (const std::exception&) {
          // a table being written; the next poll reads it
        }
      }
      done += c.problems;
      failures += c.failures;
    }
  if (first_ < 0) first_ = done;
  if (done == last_) return;
  last_ = done;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int fresh = done - first_;
  const std::string eta = fresh > 0 && done < total_ ? ", ETA " + duration_text(elapsed / fresh * (total_ - done)) : "";
  const std::string line = std::to_string(done) + "/" + std::to_string(total_) + " problems, " + std::to_string(failures) +
                           " failures, " + duration_text(elapsed) + eta;
  if (tty_) {
    const int width = 30;
    const int filled = total_ > 0 ? width * done / total_ : width;
    std::cout << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << line << "    " << std::flush;
  } else if (done == total_ || done - printed_ >= std::max(1, total_ / 20)) {
    printed_ = done;
    std::cout << "progress: " << line << "\n" << std::flush;
  }
}

void ProgressDisplay::close() {
  if (tty_ && last_ >= 0) std::cout << "\n";
}

}  // namespace octamp::experiments
