#include "render/robot_mesh.h"

#include <cmath>

namespace csi::render {
namespace {

void AddBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, LinkMesh* m) {
  int base = static_cast<int>(m->vertices.size());
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d v((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(), (i & 4 ? 0.5 : -0.5) * size.z());
    m->vertices.push_back((pose * v).cast<float>());
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m->triangles.emplace_back(base + f[0], base + f[1], base + f[2]);
    m->triangles.emplace_back(base + f[0], base + f[2], base + f[3]);
  }
}

// A surface of revolution about the geometry's Z axis through `rings` (z, radius) pairs.
void AddRevolution(const std::vector<std::pair<double, double>>& rings, int segments, const Eigen::Isometry3d& pose,
                   LinkMesh* m) {
  int base = static_cast<int>(m->vertices.size());
  for (const auto& [z, r] : rings) {
    for (int k = 0; k < segments; ++k) {
      double a = 2 * M_PI * k / segments;
      m->vertices.push_back((pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z)).cast<float>());
    }
  }
  for (size_t ring = 0; ring + 1 < rings.size(); ++ring) {
    for (int k = 0; k < segments; ++k) {
      int a = base + static_cast<int>(ring) * segments + k, b = base + static_cast<int>(ring) * segments + (k + 1) % segments;
      int c = a + segments, d = b + segments;
      m->triangles.emplace_back(a, b, d);
      m->triangles.emplace_back(a, d, c);
    }
  }
  // Caps where the profile does not close.
  auto cap = [&](size_t ring, bool top) {
    if (rings[ring].second < 1e-9) return;
    int center = static_cast<int>(m->vertices.size());
    m->vertices.push_back((pose * Eigen::Vector3d(0, 0, rings[ring].first)).cast<float>());
    for (int k = 0; k < segments; ++k) {
      int a = base + static_cast<int>(ring) * segments + k, b = base + static_cast<int>(ring) * segments + (k + 1) % segments;
      if (top) m->triangles.emplace_back(center, a, b); else m->triangles.emplace_back(center, b, a);
    }
  };
  cap(0, false);
  cap(rings.size() - 1, true);
}

void AddGeometry(const robot::Geometry& g, int segments, LinkMesh* m) {
  const Eigen::Isometry3d& pose = g.link_from_geometry;
  switch (g.shape) {
    case robot::Geometry::Shape::kBox: AddBox(g.size, pose, m); break;
    case robot::Geometry::Shape::kCylinder:
      AddRevolution({{-0.5 * g.size.y(), g.size.x()}, {0.5 * g.size.y(), g.size.x()}}, segments, pose, m);
      break;
    case robot::Geometry::Shape::kSphere:
    case robot::Geometry::Shape::kCapsule: {
      double r = g.size.x(), half = g.shape == robot::Geometry::Shape::kCapsule ? 0.5 * g.size.y() : 0.0;
      std::vector<std::pair<double, double>> rings;
      const int n = segments / 2;
      for (int i = 0; i <= n; ++i) {  // lower hemisphere, then the upper one
        double a = -M_PI / 2 + (M_PI / 2) * i / n;
        rings.emplace_back(-half + r * std::sin(a), r * std::cos(a));
      }
      for (int i = 0; i <= n; ++i) {
        double a = (M_PI / 2) * i / n;
        rings.emplace_back(half + r * std::sin(a), r * std::cos(a));
      }
      AddRevolution(rings, segments, pose, m);
      break;
    }
    case robot::Geometry::Shape::kMesh:
      if (g.mesh) {
        int base = static_cast<int>(m->vertices.size());
        for (const auto& v : g.mesh->vertices) m->vertices.push_back((pose * v.cast<double>()).cast<float>());
        for (const auto& t : g.mesh->triangles) m->triangles.emplace_back(t + Eigen::Vector3i::Constant(base));
      }
      break;
  }
}

}  // namespace

std::vector<LinkMesh> BuildRobotMeshes(const robot::RobotModel& model, int segments) {
  std::vector<LinkMesh> meshes;
  for (size_t l = 0; l < model.links().size(); ++l) {
    const robot::Link& link = model.links()[l];
    LinkMesh mesh;
    mesh.link = static_cast<int>(l);
    for (const robot::Geometry& g : link.visuals.empty() ? link.collisions : link.visuals) AddGeometry(g, segments, &mesh);
    if (!mesh.triangles.empty()) meshes.push_back(std::move(mesh));
  }
  return meshes;
}

}  // namespace csi::render
