#include "engine/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ohprl::geometry {
namespace {

constexpr float kPi = 3.14159265358979323846f;

void check_segments(int segments) {
  if (segments < 3) throw std::invalid_argument("a round mesh needs at least 3 segments");
}

// A surface of revolution around z through the profile points (radius, z), listed from the
// bottom pole or rim to the top; a profile point of radius 0 is a pole (one vertex).
TriangleMesh revolve(const std::vector<Eigen::Vector2f>& profile, int segments) {
  TriangleMesh mesh;
  std::vector<std::vector<unsigned>> rings;
  for (const Eigen::Vector2f& p : profile) {
    std::vector<unsigned> ring;
    if (p.x() <= 0.0f) {
      ring.assign(static_cast<std::size_t>(segments), static_cast<unsigned>(mesh.vertices.size()));
      mesh.vertices.emplace_back(0.0f, 0.0f, p.y());
    } else {
      for (int s = 0; s < segments; ++s) {
        const float angle = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
        ring.push_back(static_cast<unsigned>(mesh.vertices.size()));
        mesh.vertices.emplace_back(p.x() * std::cos(angle), p.x() * std::sin(angle), p.y());
      }
    }
    rings.push_back(std::move(ring));
  }
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    const std::vector<unsigned>& lo = rings[r];
    const std::vector<unsigned>& hi = rings[r + 1];
    for (int s = 0; s < segments; ++s) {
      const auto a = static_cast<std::size_t>(s), b = static_cast<std::size_t>((s + 1) % segments);
      if (lo[a] != lo[b]) mesh.triangles.push_back({lo[a], lo[b], hi[b]});
      if (hi[a] != hi[b]) mesh.triangles.push_back({lo[a], hi[b], hi[a]});
    }
  }
  return mesh;
}

}  // namespace

void TriangleMesh::append(const TriangleMesh& other, const Eigen::Isometry3f& pose) {
  const auto base = static_cast<unsigned>(vertices.size());
  for (const Eigen::Vector3f& v : other.vertices) vertices.push_back(pose * v);
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriangleMesh box_mesh(const Eigen::Vector3f& h) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  // two triangles per face, outward normals
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},   // -z, +z
                    {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},   // -y, +y
                    {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};  // -x, +x
  return mesh;
}

TriangleMesh ellipsoid_mesh(const Eigen::Vector3f& radii, int segments) {
  check_segments(segments);
  const int rings = std::max(2, segments / 2);
  std::vector<Eigen::Vector2f> profile;
  for (int r = 0; r <= rings; ++r) {
    const float polar = kPi * static_cast<float>(r) / static_cast<float>(rings);  // from -z
    profile.emplace_back(r == 0 || r == rings ? 0.0f : std::sin(polar), -std::cos(polar));
  }
  TriangleMesh mesh = revolve(profile, segments);
  for (Eigen::Vector3f& v : mesh.vertices) v = v.cwiseProduct(radii);
  return mesh;
}

TriangleMesh cylinder_mesh(float radius, float half_height, int segments) {
  check_segments(segments);
  return revolve(
      {{0.0f, -half_height}, {radius, -half_height}, {radius, half_height}, {0.0f, half_height}},
      segments);
}

TriangleMesh capsule_mesh(float radius, float half_height, int segments) {
  check_segments(segments);
  const int quarter = std::max(2, segments / 4);
  std::vector<Eigen::Vector2f> profile;
  for (int r = 0; r <= quarter; ++r) {  // bottom cap, pole to equator
    const float polar = 0.5f * kPi * static_cast<float>(r) / static_cast<float>(quarter);
    profile.emplace_back(r == 0 ? 0.0f : radius * std::sin(polar),
                         -half_height - radius * std::cos(polar));
  }
  for (int r = 0; r <= quarter; ++r) {  // top cap, equator to pole
    const float polar = 0.5f * kPi * static_cast<float>(r) / static_cast<float>(quarter);
    profile.emplace_back(r == quarter ? 0.0f : radius * std::cos(polar),
                         half_height + radius * std::sin(polar));
  }
  return revolve(profile, segments);
}

TriangleMesh plane_mesh(float half_x, float half_y) {
  TriangleMesh mesh;
  mesh.vertices = {{-half_x, -half_y, 0.0f},
                   {half_x, -half_y, 0.0f},
                   {half_x, half_y, 0.0f},
                   {-half_x, half_y, 0.0f}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

}  // namespace ohprl::geometry
