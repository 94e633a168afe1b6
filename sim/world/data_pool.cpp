#include "sim/world/data_pool.hpp"

namespace octamp::sim {

void MjDataDeleter::operator()(mjData* d) const noexcept {
  if (pool) {
    pool->giveBack(d);
  } else {
    mj_deleteData(d);
  }
}

DataPool::~DataPool() {
  for (mjData* d : idle_) mj_deleteData(d);
}

mjData* DataPool::takeIdle() {
  const std::lock_guard lock(mutex_);
  if (idle_.empty()) return nullptr;
  mjData* d = idle_.back();
  idle_.pop_back();
  return d;
}

void DataPool::giveBack(mjData* d) noexcept {
  if (d == nullptr) return;
  {
    const std::lock_guard lock(mutex_);
    if (idle_.size() < kKept) {
      idle_.push_back(d);
      return;
    }
  }
  mj_deleteData(d);
}

MjDataPtr DataPool::make() {
  mjData* d = takeIdle();
  if (d != nullptr) {
    mj_resetData(model_, d);
  } else {
    d = mj_makeData(model_);
  }
  return {d, MjDataDeleter{shared_from_this()}};
}

MjDataPtr DataPool::copy(const mjData* source) {
  mjData* d = takeIdle();
  d = mj_copyData(d, model_, source);
  return {d, MjDataDeleter{shared_from_this()}};
}

std::size_t DataPool::idle() const {
  const std::lock_guard lock(mutex_);
  return idle_.size();
}

}  // namespace octamp::sim
