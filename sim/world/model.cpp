#include "sim/world/model.hpp"

#include "core/installation/data_location.hpp"

#include <array>
#include <cstring>

#include "sim/world/error.hpp"
#include "sim/world/mujoco_errors.hpp"

namespace octamp::sim {

namespace {

constexpr std::size_t kErrorLength = 1024;

// mjVFS is megabytes large, so it lives on the heap; its file buffers are MuJoCo's to free.
struct VirtualFileSystem {
  std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
  VirtualFileSystem() { mj_defaultVFS(vfs.get()); }
  VirtualFileSystem(const VirtualFileSystem&) = delete;
  VirtualFileSystem& operator=(const VirtualFileSystem&) = delete;
  ~VirtualFileSystem() { mj_deleteVFS(vfs.get()); }
};

}  // namespace

Model Model::fromFile(const std::filesystem::path& path) {
  installMuJoCoHandlers();
  if (!std::filesystem::exists(path)) {
    throw ModelLoadError(path.string() + ": no such model file");
  }
  std::array<char, kErrorLength> error{};
  MjModelPtr model(mj_loadXML(path.string().c_str(), nullptr, error.data(), error.size()));
  if (!model) {
    // MuJoCo's message already names the element and line ("Element 'geom', line 12")
    throw ModelLoadError(path.string() + ": " + error.data());
  }
  if (error[0] != '\0') {
    // the compiler accepted the file with a warning; octamp treats that as a broken model
    throw ModelLoadError(path.string() + ": compiled with a warning: " + error.data());
  }
  return Model(std::move(model), path.string());
}

Model Model::fromXmlString(std::string_view xml, const std::string& name) {
  installMuJoCoHandlers();
  VirtualFileSystem files;
  mjVFS* vfs = files.vfs.get();
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw ModelLoadError(name + ": cannot create a virtual file for the model text");
  }
  const int index = mj_findFileVFS(vfs, name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::array<char, kErrorLength> error{};
  MjModelPtr model(mj_loadXML(name.c_str(), vfs, error.data(), error.size()));
  if (!model) {
    throw ModelLoadError(name + ": " + error.data());
  }
  if (error[0] != '\0') {
    throw ModelLoadError(name + ": compiled with a warning: " + error.data());
  }
  return Model(std::move(model), name);
}

Model Model::scene(const std::string& name) {
  return fromFile(installation::data_dir() / "models" / "scenes" / (name + ".xml"));
}

std::shared_ptr<const mjModel> Model::collidingOnly(const std::vector<bool>& keep) const {
  const mjModel* m = model_.get();
  if (keep.size() != static_cast<std::size_t>(m->ngeom))
    throw SimError(source_ + ": collidingOnly needs one entry per geom (" + std::to_string(m->ngeom) + "), got " +
                   std::to_string(keep.size()));
  const std::lock_guard lock(filtered_->mutex);
  for (const auto& [kept, made] : filtered_->made)
    if (kept == keep) return made;
  mjModel* copy = nullptr;
  callMuJoCo(source_, "mj_copyModel", nullptr, [&] { copy = mj_copyModel(nullptr, m); });
  if (copy == nullptr) throw SimError(source_ + ": mj_copyModel failed (out of memory?)");
  std::shared_ptr<const mjModel> made(copy, MjModelDeleter{});
  for (int g = 0; g < m->ngeom; ++g) {
    if (keep[static_cast<std::size_t>(g)]) continue;
    copy->geom_contype[g] = 0;
    copy->geom_conaffinity[g] = 0;
  }
  filtered_->made.emplace_back(keep, made);
  return made;
}

int Model::findId(mjtObj type, std::string_view name) const noexcept {
  const std::string n(name);
  return mj_name2id(model_.get(), type, n.c_str());
}

std::string Model::name(mjtObj type, int id) const {
  const char* n = mj_id2name(model_.get(), type, id);
  return n != nullptr ? std::string(n) : std::string();
}

int Model::requireId(mjtObj type, std::string_view name, const char* kind) const {
  const int id = findId(type, name);
  if (id < 0) {
    throw NameError(source_ + ": no " + kind + " named '" + std::string(name) + "'");
  }
  return id;
}

int Model::bodyId(std::string_view name) const { return requireId(mjOBJ_BODY, name, "body"); }
int Model::jointId(std::string_view name) const { return requireId(mjOBJ_JOINT, name, "joint"); }
int Model::geomId(std::string_view name) const { return requireId(mjOBJ_GEOM, name, "geom"); }
int Model::siteId(std::string_view name) const { return requireId(mjOBJ_SITE, name, "site"); }
int Model::actuatorId(std::string_view name) const {
  return requireId(mjOBJ_ACTUATOR, name, "actuator");
}

}  // namespace octamp::sim
