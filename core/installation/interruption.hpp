#pragma once
// A request to stop a long computation (a batch, a solve, a search) early, made from a signal
// handler and honoured where the work can stop cleanly: between physics steps and between runs.
// The command line never requests it (Ctrl-C ends its processes); an embedding that keeps its
// own SIGINT handling, such as the Python module, does.

namespace octamp::installation {

/// Thrown where an interrupt request is honoured. Deliberately not a std::exception: no handler
/// that turns an error into a failed action or run may swallow it.
class Interrupted final {
 public:
  [[nodiscard]] const char* what() const noexcept { return "interrupted"; }
};

/// Asks running work to stop. Async-signal-safe.
void request_interrupt() noexcept;
/// Withdraws the request (before new work starts).
void clear_interrupt() noexcept;
[[nodiscard]] bool interrupt_requested() noexcept;
/// @throws Interrupted when an interrupt was requested.
void throw_if_interrupted();

}  // namespace octamp::installation
