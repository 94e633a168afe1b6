#pragma once
// Object-centered predicates from geometry (paper Sec. II-A): poses, bounding boxes and
// contacts in, grounded facts out. Pure: the sim layer fills an Observation from MuJoCo.
//
// Each object has six sides in its own frame: top (+z), bottom (-z) and four lateral ones.
// A contact between A and B is assigned to the side of A whose outward normal best matches
// the direction from A to B, and likewise for B; a side with no contact relates to `air`:
//   top    -> (on X Y)      bottom -> (under X Y)      lateral -> (side X Y)
// so an upright cup on tablem gives (under c tablem) (on tablem c) and an upside-down one
// (on c tablem) (on tablem c): orientation falls out of the representation.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/pose.hpp"

namespace octamp::predicates {

/// The six sides of an object in its own frame, named by their outward normals: top +z,
/// bottom -z, and the four lateral sides +x, -x, +y, -y.
enum class Side { Top, Bottom, PlusX, MinusX, PlusY, MinusY };

/// True for the four sides around an object (not top or bottom). The domains have one lateral
/// relation, `side`: a contact on any of them is `(side x y)`, and `(side x air)` holds only
/// when all four are free (a side grasp needs room all around).
[[nodiscard]] constexpr bool is_lateral(Side s) { return s != Side::Top && s != Side::Bottom; }

/// One manipulable object as observed.
struct ObservedObject {
  std::string name;              ///< PDDL name, lower-case
  geometry::Pose pose;           ///< world_T_object
  Eigen::AlignedBox3d local_box; ///< bounding box in the object's own frame
  bool holds_objects = false;    ///< an open vessel other objects can be `in` (a cup covering the bottle)
};

/// A contact between two named things: objects, the table (`table_name`) or one of its parts,
/// or the hand.
struct ObservedContact {
  std::string a;
  std::string b;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< world, unit, from a towards b
  double distance = 0.0;                               ///< signed gap; negative when penetrating
};

/// A table part: the world x-y rectangle of the table top it covers.
struct TablePartRegion {
  std::string name;
  Eigen::AlignedBox2d region;
};

/// Everything the reader needs from one instant of the scene.
struct Observation {
  std::vector<ObservedObject> objects;
  std::vector<ObservedContact> contacts;
  std::string table_name = "table";
  std::string hand_name = "hand";
  std::vector<TablePartRegion> parts;
  /// The object both fingers grasp, if any (decided by the sim layer from finger contacts).
  std::optional<std::string> held;
  /// The wrist (flange) of the hand, world: the side of the held object facing it is the side
  /// the hand holds (a top grasp pinches lateral faces but holds the object "from its top").
  /// Not the pinch centre, which lies inside the object.
  Eigen::Vector3d hand_position = Eigen::Vector3d::Zero();
  /// Number of water particles inside each container.
  std::vector<std::pair<std::string, int>> particles_inside;
};

/// Which relations the task's domain speaks about, and the names of its abstract objects.
struct Vocabulary {
  bool lateral = true;  ///< emit (side X Y); the stacking domain has no lateral relation
  std::string air = "air";
  std::string hand = "hand";
  std::string water = "water";

  [[nodiscard]] static Vocabulary stacking() { return {false, "air", "hand", "water"}; }
  [[nodiscard]] static Vocabulary pouring() { return {true, "air", "hand", "water"}; }
};

/// Named tolerances of the reader; defaults suit a settled MuJoCo scene.
struct Tolerances {
  /// Contacts with a larger gap (m) are not touching (MuJoCo reports contacts within margin).
  double max_contact_gap = 0.002;
  /// Particles inside a container before it counts as containing water.
  int min_water_particles = 5;
  /// Containment: a point must lie this far (m) inside the container's box, not on its skin.
  double containment_margin = 0.002;
};

/// Bad observation (e.g. an object resting on the table outside every part).
class PredicateError : public std::runtime_error {
 public:
  explicit PredicateError(const std::string& m) : std::runtime_error(m) {}
};

/// The side of the object at `world_T_object` that the world direction `d` leaves it by.
[[nodiscard]] Side side_of(const geometry::Pose& world_T_object, const Eigen::Vector3d& d);

/// The grounded facts of the observation, sorted and without duplicates, e.g. "(on tablem whiteb)".
/// @throws PredicateError when a contact cannot be attributed (unknown name, no table part).
[[nodiscard]] std::vector<std::string> read_facts(const Observation& o, const Vocabulary& v,
                                                  const Tolerances& t = {});

}  // namespace octamp::predicates
