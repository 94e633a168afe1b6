#pragma once
// Recycled mjData allocations of one model.

#include <memory>
#include <mutex>
#include <vector>

#include <mujoco/mujoco.h>

namespace octamp::sim {

class DataPool;

/// Gives an mjData back to the pool it came from, or deletes it when it came from none.
struct MjDataDeleter {
  std::shared_ptr<DataPool> pool;
  void operator()(mjData* d) const noexcept;
};
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// The mjData a model's Worlds, clones and scratch copies are made of. Making one from nothing
/// clears its 1.6 MB buffer (pouring scene) and faults in the pages of its stack on first use;
/// the teacher's rehearsals and every copy of a controller make one, thousands per batch. A
/// data given back is reset (mj_resetData: the buffer cleared, the header as new) or copied
/// over (mj_copyData), so what `make` and `copy` return is field for field what mj_makeData
/// and mj_copyData(nullptr, ...) would; only the stack, MuJoCo's scratch space, keeps old
/// bytes, as a fresh allocation keeps whatever malloc left. Thread-safe.
class DataPool : public std::enable_shared_from_this<DataPool> {
 public:
  explicit DataPool(const mjModel* model) : model_(model) {}
  DataPool(const DataPool&) = delete;
  DataPool& operator=(const DataPool&) = delete;
  ~DataPool();

  /// A data as mj_makeData makes it, or null when MuJoCo cannot allocate one.
  [[nodiscard]] MjDataPtr make();
  /// A data as mj_copyData(nullptr, model, source) makes it, or null.
  [[nodiscard]] MjDataPtr copy(const mjData* source);

  /// Datas waiting to be used again (at most kKept).
  [[nodiscard]] std::size_t idle() const;
  static constexpr std::size_t kKept = 4;

 private:
  friend struct MjDataDeleter;
  void giveBack(mjData* d) noexcept;
  [[nodiscard]] mjData* takeIdle();

  const mjModel* model_;
  mutable std::mutex mutex_;
  std::vector<mjData*> idle_;
};

}  // namespace octamp::sim
