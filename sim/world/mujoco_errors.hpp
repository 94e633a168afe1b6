#pragma once
// MuJoCo's errors as C++ exceptions and its warnings as text kept by the caller. MuJoCo 2.2 ends
// the process in mju_error (after waiting for Enter) unless a handler is installed, and its code
// goes on after a handler that returns (past the end of its stack on an overflow).

#include <mujoco/mujoco.h>

#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sim/world/error.hpp"

namespace octamp::sim {

/// Installs octamp's mju_user_error and mju_user_warning (once per process, thread-safe). Model
/// and World call it; code that calls MuJoCo before either exists calls it first.
void installMuJoCoHandlers();

namespace detail {
/// Runs call(context) with this thread's error handler armed; false when MuJoCo raised an error,
/// whose message is then lastMuJoCoError(). Warnings raised meanwhile are appended to `warnings`.
bool runCatchingMuJoCoError(void (*call)(void*), void* context, std::vector<std::string>* warnings) noexcept;
[[nodiscard]] std::string lastMuJoCoError();
/// "<source>: MuJoCo error in <operation>: <message>", with the stack's size on an overflow.
[[nodiscard]] std::string errorText(const std::string& source, const char* operation, const mjData* d,
                                    const std::string& message);
}  // namespace detail

/// Runs `call`, which must only call MuJoCo and hold nothing with a destructor (MuJoCo's error
/// leaves it by longjmp). @returns MuJoCo's error message, or nothing when the call ran through.
/// `d`'s stack is put back where it was when the call is cut short; `warnings`, when given, gets
/// the text of every warning MuJoCo raised during the call.
template <typename Call>
[[nodiscard]] std::optional<std::string> catchMuJoCoError(mjData* d, Call&& call,
                                                          std::vector<std::string>* warnings = nullptr) {
  using Callable = std::remove_reference_t<Call>;
  const int mark = d != nullptr ? d->pstack : 0;
  void* context = const_cast<void*>(static_cast<const void*>(std::addressof(call)));
  if (detail::runCatchingMuJoCoError(+[](void* c) { (*static_cast<Callable*>(c))(); }, context, warnings))
    return std::nullopt;
  if (d != nullptr) d->pstack = mark;
  return detail::lastMuJoCoError();
}

/// catchMuJoCoError that throws MuJoCoError("<source>: MuJoCo error in <operation>: <message>").
template <typename Call>
void callMuJoCo(const std::string& source, const char* operation, mjData* d, Call&& call,
                std::vector<std::string>* warnings = nullptr) {
  if (std::optional<std::string> error = catchMuJoCoError(d, std::forward<Call>(call), warnings))
    throw MuJoCoError(detail::errorText(source, operation, d, *error));
}

}  // namespace octamp::sim
