#pragma once
// A private mjData for computations that must not touch the simulation's own state.

#include <mujoco/mujoco.h>

#include "sim/world/model.hpp"

namespace octamp::sim {

/// A scratch mjData (the controller's IK, its detour checks), from the model's DataPool.
/// Copyable (mj_copyData), so that a copy of a controller — the teacher trying a motion on a
/// copy of the scene — behaves bit for bit like the original.
class ScratchData {
 public:
  explicit ScratchData(const Model& model) : data_(model.dataPool().make()) {}
  // the pool the data came from is its deleter's
  ScratchData(const ScratchData& other) : data_(other.data_.get_deleter().pool->copy(other.data_.get())) {}
  ScratchData& operator=(const ScratchData& other) {
    if (this != &other) *this = ScratchData(other);
    return *this;
  }
  ScratchData(ScratchData&&) noexcept = default;
  ScratchData& operator=(ScratchData&&) noexcept = default;
  ~ScratchData() = default;
  [[nodiscard]] mjData* get() const noexcept { return data_.get(); }
  explicit operator bool() const noexcept { return static_cast<bool>(data_); }

 private:
  MjDataPtr data_;
};

}  // namespace octamp::sim
