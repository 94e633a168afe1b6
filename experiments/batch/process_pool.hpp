#pragma once
// Independent pieces of work (a batch's runs) spread over child processes: runs share
// nothing, and a process per run keeps a crash or a kill of one run from touching the others,
// while results stay identical whatever the number of processes.

#include <functional>
#include <vector>

namespace octamp::experiments {

/// Runs work(0) … work(count-1), each in a child process of its own, at most `jobs` at a time,
/// in index order. work's return value is the child's exit code; an exception escaping it is
/// printed and exits with 1. `poll` runs in the parent about every 200 ms while children run
/// (progress display). Returns every piece's exit code (128+signal for a child killed).
/// @throws installation::Interrupted on an interrupt request, after ending the running children.
std::vector<int> run_in_processes(int count, int jobs, const std::function<int(int)>& work,
                                  const std::function<void()>& poll);

}  // namespace octamp::experiments
