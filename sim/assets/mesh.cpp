#include "sim/assets/mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstring>
#include <utility>
#include <fstream>
#include <numbers>

namespace octamp::sim {

AlignedBox TriangleMesh::bounds() const {
  AlignedBox box;
  for (const Eigen::Vector3d& v : vertices) {
    box.extend(v);
  }
  return box;
}

double TriangleMesh::volume() const {
  // divergence theorem: sum of signed tetrahedra against the origin
  double v = 0.0;
  for (const auto& f : faces) {
    v += vertices[f[0]].dot(vertices[f[1]].cross(vertices[f[2]])) / 6.0;
  }
  return v;
}

TriangleMesh revolve(const std::vector<Eigen::Vector2d>& profile, int segments) {
  TriangleMesh mesh;
  const int n = static_cast<int>(profile.size());
  // one ring of vertices per profile point; points on the axis collapse to one vertex
  std::vector<std::vector<std::uint32_t>> rings(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = profile[static_cast<std::size_t>(i)];
    const int count = p.x() < 1e-12 ? 1 : segments;
    for (int k = 0; k < count; ++k) {
      const double a = 2.0 * std::numbers::pi * k / segments;
      rings[static_cast<std::size_t>(i)].push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
      mesh.vertices.emplace_back(p.x() * std::cos(a), p.x() * std::sin(a), p.y());
    }
  }
  const auto at = [&](int ring, int k) {
    const auto& r = rings[static_cast<std::size_t>(ring)];
    return r.size() == 1 ? r[0] : r[static_cast<std::size_t>(k % segments)];
  };
  for (int i = 0; i + 1 < n; ++i) {
    for (int k = 0; k < segments; ++k) {
      const std::uint32_t a = at(i, k), b = at(i, k + 1), c = at(i + 1, k), d = at(i + 1, k + 1);
      if (a != b) mesh.faces.push_back({a, b, c});
      if (c != d) mesh.faces.push_back({b, d, c});
    }
  }
  if (mesh.volume() < 0.0) {
    // the profile ran clockwise: turn every face so the normals point outwards
    for (auto& f : mesh.faces) std::swap(f[1], f[2]);
  }
  return mesh;
}

TriangleMesh linkShell(double radius, double z0, double z1, int segments) {
  std::vector<Eigen::Vector2d> profile;
  const int arc = 8;
  // bottom cap, side, top cap: counter-clockwise from the bottom pole
  for (int i = 0; i <= arc; ++i) {
    const double a = -std::numbers::pi / 2.0 + (std::numbers::pi / 2.0) * i / arc;
    profile.emplace_back(radius * std::cos(a), z0 + radius * std::sin(a));
  }
  for (int i = 0; i <= arc; ++i) {
    const double a = (std::numbers::pi / 2.0) * i / arc;
    profile.emplace_back(radius * std::cos(a), z1 + radius * std::sin(a));
  }
  profile.front().x() = 0.0;
  profile.back().x() = 0.0;
  return revolve(profile, segments);
}

void writeBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    throw MeshError(path.string() + ": cannot open for writing");
  }
  std::array<char, 80> header{};
  const char* title = "octamp generated mesh";
  std::memcpy(header.data(), title, std::strlen(title));
  out.write(header.data(), header.size());
  const auto count = static_cast<std::uint32_t>(mesh.faces.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& c = mesh.vertices[f[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    std::array<float, 12> record{};
    for (int i = 0; i < 3; ++i) {
      record[static_cast<std::size_t>(i)] = static_cast<float>(n[i]);
      record[static_cast<std::size_t>(3 + i)] = static_cast<float>(a[i]);
      record[static_cast<std::size_t>(6 + i)] = static_cast<float>(b[i]);
      record[static_cast<std::size_t>(9 + i)] = static_cast<float>(c[i]);
    }
    out.write(reinterpret_cast<const char*>(record.data()), sizeof(float) * record.size());
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), sizeof attributes);
  }
  if (!out) {
    throw MeshError(path.string() + ": write failed");
  }
}

TriangleMesh importMesh(const std::filesystem::path& path) {
  Assimp::Importer importer;
  // assimp turns a COLLADA file declared Z_UP into its own Y-up frame, which would lay the mesh
  // on its side in MuJoCo's Z-up world; every format is read in the coordinates it was written in
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    throw MeshError(path.string() + ": " +
                    (scene == nullptr ? std::string(importer.GetErrorString()) : std::string("no meshes in file")));
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices == 3) {
        mesh.faces.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
      }
    }
  }
  return mesh;
}

AlignedBox convertToStl(const std::filesystem::path& input, const std::filesystem::path& stl_output) {
  const TriangleMesh mesh = importMesh(input);
  writeBinaryStl(mesh, stl_output);
  return mesh.bounds();
}

}  // namespace octamp::sim
