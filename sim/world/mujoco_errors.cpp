#include "sim/world/mujoco_errors.hpp"

#include <array>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace octamp::sim {

namespace {

struct Guard {
  std::jmp_buf jump;
  std::vector<std::string>* warnings = nullptr;
};

thread_local Guard* t_guard = nullptr;  // the innermost runCatchingMuJoCoError of this thread
thread_local std::array<char, 1024> t_error{};

// An error leaves MuJoCo by longjmp to the setjmp before the call, as MuJoCo's Python bindings do:
// a C++ exception thrown through its C frames is undefined, and a handler that returns lets it go on.
[[noreturn]] void onError(const char* message) {
  if (t_guard == nullptr) {
    std::fprintf(stderr, "MuJoCo error outside a guarded call, octamp stops: %s\n", message);
    std::abort();
  }
  std::snprintf(t_error.data(), t_error.size(), "%s", message);
  std::longjmp(t_guard->jump, 1);
}

// Not MuJoCo's own handler, which appends to MUJOCO_LOG.TXT in the working directory and prints to
// stdout (into a batch's progress or a JSON report); the caller's list keeps the text.
void onWarning(const char* message) {
  std::fprintf(stderr, "MuJoCo warning: %s\n", message);
  if (t_guard != nullptr && t_guard->warnings != nullptr) {
    try {
      t_guard->warnings->emplace_back(message);
    } catch (...) {  // nothing may unwind into MuJoCo; the text is on stderr already
    }
  }
}

}  // namespace

void installMuJoCoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = &onError;
    mju_user_warning = &onWarning;
  });
}

namespace detail {

bool runCatchingMuJoCoError(void (*call)(void*), void* context, std::vector<std::string>* warnings) noexcept {
  installMuJoCoHandlers();
  Guard guard;
  guard.warnings = warnings;
  Guard* const outer = t_guard;  // set before setjmp and never changed: valid after the longjmp
  t_guard = &guard;
  if (setjmp(guard.jump) != 0) {
    t_guard = outer;
    return false;
  }
  call(context);
  t_guard = outer;
  return true;
}

std::string lastMuJoCoError() { return t_error.data(); }

std::string errorText(const std::string& source, const char* operation, const mjData* d, const std::string& message) {
  std::string text = source + ": MuJoCo error in " + operation + ": " + message;
  if (d != nullptr && message.rfind("Stack overflow", 0) == 0)
    text += " (the model's <size nstack> gives " + std::to_string(d->nstack) + " numbers)";
  return text;
}

}  // namespace detail

}  // namespace octamp::sim
