#pragma once
// The one error type of the rendering module: GL/OSMesa unavailable, bad camera, bad size, I/O.

#include <stdexcept>
#include <string>

namespace octamp::sim {

/// A rendering request that cannot be met; the message says what was asked and why it failed.
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace octamp::sim
