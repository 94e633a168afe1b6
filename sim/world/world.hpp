#pragma once
// The mutable half of a simulation: one run's state over a shared, immutable Model.

#include <string>
#include <string_view>
#include <vector>

#include "sim/world/geometry.hpp"
#include "sim/world/model.hpp"

namespace octamp::sim {

/// Full physical state of a World: enough to continue bit-identically after restore().
struct WorldState {
  double time = 0.0;
  std::vector<double> qpos;
  std::vector<double> qvel;
  std::vector<double> act;
  std::vector<double> ctrl;
  std::vector<double> qacc_warmstart;  // the solver's warm start changes the next step's result
  std::vector<double> mocap_pos;
  std::vector<double> mocap_quat;
};

/// One contact between two bodies, in world coordinates.
struct Contact {
  int body1 = -1;
  int body2 = -1;
  int geom1 = -1;
  int geom2 = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // from body1 towards body2
  double depth = 0.0;                                  // penetration, positive when overlapping
  double normal_force = 0.0;                           // newtons, >= 0
};

/// A simulation run: mjData over a Model the caller keeps alive. Move-only; clone() copies.
/// Every step checks for divergence and throws DivergenceError instead of going on silently;
/// an error MuJoCo raises inside a call throws MuJoCoError (a DivergenceError) naming its message.
class World {
 public:
  explicit World(const Model& model);
  World(World&&) noexcept = default;
  World& operator=(World&&) noexcept = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World() = default;

  /// An independent copy of this run (same model, same state).
  [[nodiscard]] World clone() const;

  [[nodiscard]] const Model& model() const noexcept { return *model_; }
  [[nodiscard]] const mjModel* rawModel() const noexcept { return model_->raw(); }
  [[nodiscard]] const mjData* raw() const noexcept { return data_.get(); }
  /// Mutable access for controllers that write ctrl between stepBegin() and stepEnd().
  [[nodiscard]] mjData* rawMutable() noexcept { return data_.get(); }

  [[nodiscard]] double time() const noexcept { return data_->time; }
  /// MuJoCo's warnings raised by this run's calls since it was made, reset or restored, in order.
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }

  /// Advances n steps with the current controls. @throws DivergenceError.
  void step(int n = 1);
  /// First half of a step: positions, velocities, contacts and bias forces of the current state
  /// are computed, so a controller can read them and write ctrl before stepEnd().
  void stepBegin();
  /// Second half of a step: actuation, constraint solve, integration. @throws DivergenceError.
  void stepEnd();
  /// Back to the model's initial state (keyframe `key` when >= 0).
  void reset(int key = -1);
  /// Recomputes derived quantities (poses, contacts) after the state was edited.
  void forward();

  [[nodiscard]] WorldState saveState() const;
  void restoreState(const WorldState& state);

  /// Pose of a body's frame in the world.
  [[nodiscard]] Pose bodyPose(int body) const;
  [[nodiscard]] Pose bodyPose(std::string_view body) const { return bodyPose(model_->bodyId(body)); }
  /// Pose of a site in the world.
  [[nodiscard]] Pose sitePose(int site) const;
  [[nodiscard]] Pose sitePose(std::string_view site) const { return sitePose(model_->siteId(site)); }
  /// Velocity of a body at its centre of mass (mj_objectVelocity's), world coordinates.
  [[nodiscard]] Twist bodyVelocity(int body) const;
  [[nodiscard]] Twist bodyVelocity(std::string_view body) const {
    return bodyVelocity(model_->bodyId(body));
  }
  /// Moves a free body (object) to a pose and stops it; recomputes the derived state.
  /// @throws NameError if the body has no free joint.
  void setBodyPose(std::string_view body, const Pose& pose);

  /// Bounding box of a body's collision geoms in the body's own frame.
  [[nodiscard]] AlignedBox localBoundingBox(int body) const;
  /// The bounding box of each of a body's collision geoms in the body's own frame, in the
  /// model's order (a vessel's floor plate, rim and wall plates).
  [[nodiscard]] std::vector<AlignedBox> localGeomBoxes(int body) const;
  [[nodiscard]] AlignedBox localBoundingBox(std::string_view body) const {
    return localBoundingBox(model_->bodyId(body));
  }
  /// Axis-aligned world box around a body's collision geoms in its current pose.
  [[nodiscard]] AlignedBox worldBoundingBox(int body) const;

  /// All active contacts (penetrating or within margin), with their normal forces.
  [[nodiscard]] std::vector<Contact> contacts() const;
  /// True when any geom of body a touches any geom of body b.
  [[nodiscard]] bool inContact(int body_a, int body_b) const;
  /// Bodies touching the given body (each listed once, in id order).
  [[nodiscard]] std::vector<int> bodiesTouching(int body) const;

  /// Names of the bodies that carry a free joint and are not water beads: the manipulable objects.
  [[nodiscard]] std::vector<std::string> objectNames() const;

  /// Largest |v| of all degrees of freedom, for "at rest" checks.
  [[nodiscard]] double maxSpeed() const;

 private:
  World(const Model& model, MjDataPtr data) : model_(&model), data_(std::move(data)) {}
  void checkHealth() const;
  /// Runs a MuJoCo call on this run's data: its error becomes MuJoCoError, its warnings warnings_.
  template <typename Call>
  void engine(const char* operation, Call&& call);

  const Model* model_;
  MjDataPtr data_;
  std::vector<std::string> warnings_;
};

}  // namespace octamp::sim
