# Where a process's wall time goes, by named scopes: what the speed benchmarks print.
target_sources(octamp_core PRIVATE time_ledger.cpp)
