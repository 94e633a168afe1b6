#pragma once
// The immutable half of a simulation: a compiled MuJoCo model, shared read-only by every World.

#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>
#include <string_view>
#include <filesystem>

#include <mujoco/mujoco.h>

#include "sim/world/data_pool.hpp"

namespace octamp::sim {

/// Deleter so MuJoCo's compiled model lives in a unique_ptr.
struct MjModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;

/// A compiled MJCF model. Move-only; const after loading, so one Model serves many Worlds.
class Model {
 public:
  /// Compiles an MJCF (or URDF) file. @throws ModelLoadError with file, line and MuJoCo's message.
  [[nodiscard]] static Model fromFile(const std::filesystem::path& path);
  /// Compiles MJCF text; `name` labels it in error messages. Includes are not resolved.
  [[nodiscard]] static Model fromXmlString(std::string_view xml, const std::string& name = "inline.xml");
  /// Loads a scene by name from <data>/models/scenes/<name>.xml (installation::data_dir()) (e.g. "stacking").
  [[nodiscard]] static Model scene(const std::string& name);

  Model(Model&&) noexcept = default;
  Model& operator=(Model&&) noexcept = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  ~Model() = default;

  [[nodiscard]] const mjModel* raw() const noexcept { return model_.get(); }
  /// Where the model came from, for messages.
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] double timestep() const noexcept { return model_->opt.timestep; }
  /// Where this model's Worlds and scratch datas are made and given back to.
  [[nodiscard]] DataPool& dataPool() const noexcept { return *pool_; }
  /// A copy of this model in which only the geoms `keep` marks take part in collision detection
  /// (the others' contype and conaffinity are 0), for checks on a scratch data that look at
  /// some pairs only: the pairs of kept geoms give the same contacts, in the same order (MuJoCo
  /// sorts its pairs by body), as here. Same sizes, so this model's datas serve it. Made once
  /// per `keep` and shared. @throws SimError when `keep` does not have one entry per geom.
  [[nodiscard]] std::shared_ptr<const mjModel> collidingOnly(const std::vector<bool>& keep) const;

  /// Id of a named element. @throws NameError naming the element and the model.
  [[nodiscard]] int bodyId(std::string_view name) const;
  [[nodiscard]] int jointId(std::string_view name) const;
  [[nodiscard]] int geomId(std::string_view name) const;
  [[nodiscard]] int siteId(std::string_view name) const;
  [[nodiscard]] int actuatorId(std::string_view name) const;
  /// Id or -1 when the model has no such element.
  [[nodiscard]] int findId(mjtObj type, std::string_view name) const noexcept;
  /// Name of an element, or "" when it has none.
  [[nodiscard]] std::string name(mjtObj type, int id) const;
  [[nodiscard]] std::string bodyName(int id) const { return name(mjOBJ_BODY, id); }

 private:
  Model(MjModelPtr model, std::string source)
      : model_(std::move(model)),
        source_(std::move(source)),
        pool_(std::make_shared<DataPool>(model_.get())),
        filtered_(std::make_shared<FilteredModels>()) {}
  [[nodiscard]] int requireId(mjtObj type, std::string_view name, const char* kind) const;

  MjModelPtr model_;
  std::string source_;
  std::shared_ptr<DataPool> pool_;
  struct FilteredModels {
    std::mutex mutex;
    std::vector<std::pair<std::vector<bool>, std::shared_ptr<const mjModel>>> made;
  };
  std::shared_ptr<FilteredModels> filtered_;
};

}  // namespace octamp::sim
