#pragma once
// Typed errors of the sim layer; every message names the file (and line) and MuJoCo's own words.

#include <stdexcept>
#include <string>

namespace octamp::sim {

/// Base of every error thrown by octamp::sim.
class SimError : public std::runtime_error {
 public:
  explicit SimError(const std::string& message) : std::runtime_error(message) {}
};

/// A model file or string could not be compiled; what() holds the file, line and MuJoCo's message.
class ModelLoadError : public SimError {
 public:
  explicit ModelLoadError(const std::string& message) : SimError(message) {}
};

/// A name (body, joint, site, actuator, geom) the caller asked for does not exist in the model.
class NameError : public SimError {
 public:
  explicit NameError(const std::string& message) : SimError(message) {}
};

/// The simulation diverged (NaN/instability warning, contact buffer full); the state is invalid.
class DivergenceError : public SimError {
 public:
  explicit DivergenceError(const std::string& message) : SimError(message) {}
};

/// MuJoCo stopped a computation with an error (mju_error: its stack overflowed, memory ran out);
/// the state is invalid as after a divergence, so whoever handles one handles this.
class MuJoCoError : public DivergenceError {
 public:
  explicit MuJoCoError(const std::string& message) : DivergenceError(message) {}
};

}  // namespace octamp::sim
