#pragma once
// Triangle meshes: the project's own generated visual meshes (surfaces of revolution), written
// as binary STL for MuJoCo, and any mesh file assimp reads (STL, OBJ, PLY, glTF, COLLADA, ...).

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "sim/world/error.hpp"
#include "sim/world/geometry.hpp"

namespace octamp::sim {

/// A mesh file could not be read or written; what() names the file and assimp's message.
class MeshError : public SimError {
 public:
  explicit MeshError(const std::string& message) : SimError(message) {}
};

/// Indexed triangle mesh in its own frame, counter-clockwise faces seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;

  /// Axis-aligned bounding box of the vertices (empty for an empty mesh).
  [[nodiscard]] AlignedBox bounds() const;
  /// Enclosed volume (positive for a closed, outward-facing mesh), m^3.
  [[nodiscard]] double volume() const;
};

/// Closed solid of revolution about +z. `profile` lists (radius, height) points going round the
/// cross-section counter-clockwise (outside up, inside down); it should start and end on the
/// axis (radius 0), which closes the solid.
[[nodiscard]] TriangleMesh revolve(const std::vector<Eigen::Vector2d>& profile, int segments = 48);

/// A capsule-like shell of a robot link: radius r from z0 to z1 with rounded ends.
[[nodiscard]] TriangleMesh linkShell(double radius, double z0, double z1, int segments = 32);

/// Writes a binary STL (MuJoCo 2.2 reads it). @throws MeshError.
void writeBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& path);

/// Reads any format assimp supports, merging all its meshes into one, in the axes as written
/// (node transforms applied; a COLLADA up_axis is not turned into Y-up). Lengths are the file's
/// numbers, except that a COLLADA file's declared <unit> is converted to metres, MuJoCo's unit.
/// @throws MeshError with the file name and assimp's message.
[[nodiscard]] TriangleMesh importMesh(const std::filesystem::path& path);

/// Converts a user mesh in any assimp format (PLY, glTF, COLLADA, OBJ, ...) into a binary STL
/// that a scene can reference, and returns its bounding box in the mesh's own frame.
/// @throws MeshError.
AlignedBox convertToStl(const std::filesystem::path& input, const std::filesystem::path& stl_output);

}  // namespace octamp::sim
