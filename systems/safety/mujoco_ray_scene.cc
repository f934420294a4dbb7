#include "systems/safety/mujoco_ray_scene.h"

#include <stdexcept>
#include <string>

namespace ohprl::safety {
namespace {

using geometry::TriangleMesh;

// what mj_ray skips: a transparent geom (its own rgba, or its material's)
bool invisible(const mjModel* m, int g) {
  const int material = m->geom_matid[g];
  const float alpha = material >= 0 ? m->mat_rgba[4 * material + 3] : m->geom_rgba[4 * g + 3];
  return alpha == 0.0f;
}

TriangleMesh geom_mesh(const mjModel* m, int g, int segments) {
  const mjtNum* s = m->geom_size + 3 * g;
  const auto f = [](mjtNum x) { return static_cast<float>(x); };
  switch (m->geom_type[g]) {
    case mjGEOM_PLANE: {
      // a size of 0 means infinite: 10 m is far beyond any workspace here
      const float hx = s[0] > 0 ? f(s[0]) : 10.0f, hy = s[1] > 0 ? f(s[1]) : 10.0f;
      return geometry::plane_mesh(hx, hy);
    }
    case mjGEOM_SPHERE:
      return geometry::ellipsoid_mesh(Eigen::Vector3f::Constant(f(s[0])), segments);
    case mjGEOM_CAPSULE:
      return geometry::capsule_mesh(f(s[0]), f(s[1]), segments);
    case mjGEOM_ELLIPSOID:
      return geometry::ellipsoid_mesh(Eigen::Vector3f(f(s[0]), f(s[1]), f(s[2])), segments);
    case mjGEOM_CYLINDER:
      return geometry::cylinder_mesh(f(s[0]), f(s[1]), segments);
    case mjGEOM_BOX:
      return geometry::box_mesh(Eigen::Vector3f(f(s[0]), f(s[1]), f(s[2])));
    case mjGEOM_MESH: {
      const int id = m->geom_dataid[g];
      TriangleMesh mesh;
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[id];
      for (int i = 0; i < m->mesh_vertnum[id]; ++i)
        mesh.vertices.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      const int* face = m->mesh_face + 3 * m->mesh_faceadr[id];
      for (int t = 0; t < m->mesh_facenum[id]; ++t) {
        mesh.triangles.push_back({static_cast<unsigned>(face[3 * t]),
                                  static_cast<unsigned>(face[3 * t + 1]),
                                  static_cast<unsigned>(face[3 * t + 2])});
      }
      return mesh;
    }
    default: {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      throw std::invalid_argument("geom '" + std::string(name != nullptr ? name : "?") + "' (" +
                                  std::to_string(g) +
                                  "): ray casting supports planes, spheres, "
                                  "capsules, ellipsoids, cylinders, boxes and meshes");
    }
  }
}

Eigen::Isometry3f geom_in_body(const mjModel* m, int g) {
  const mjtNum* p = m->geom_pos + 3 * g;
  const mjtNum* q = m->geom_quat + 4 * g;  // w x y z
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() = Eigen::Quaternionf(static_cast<float>(q[0]), static_cast<float>(q[1]),
                                     static_cast<float>(q[2]), static_cast<float>(q[3]))
                      .normalized()
                      .toRotationMatrix();
  pose.translation() =
      Eigen::Vector3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  return pose;
}

Eigen::Isometry3f body_pose(const mjData* d, int body) {
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  const mjtNum* r = d->xmat + 9 * body;  // row-major
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.linear()(i, j) = static_cast<float>(r[3 * i + j]);
    pose.translation()(i) = static_cast<float>(d->xpos[3 * body + i]);
  }
  return pose;
}

}  // namespace

EntityRayScene build_ray_scene(const mjModel* m, const mjData* d, const BodyMask& mask,
                               int segments) {
  EntityRayScene out;
  for (int body = 0; body < m->nbody; ++body) {
    TriangleMesh mesh;
    std::vector<int> parts;
    for (int g = m->body_geomadr[body]; g >= 0 && g < m->body_geomadr[body] + m->body_geomnum[body];
         ++g) {
      if (invisible(m, g)) continue;
      const std::size_t before = mesh.triangles.size();
      mesh.append(geom_mesh(m, g, segments), geom_in_body(m, g));
      parts.insert(parts.end(), mesh.triangles.size() - before, g);
    }
    if (mesh.empty()) continue;
    const int index = out.scene.add_body(mesh, mask(body), std::move(parts));
    out.scene.set_pose(index, body_pose(d, body));
    out.mujoco_body.push_back(body);
  }
  out.scene.commit();
  return out;
}

void update_ray_scene(EntityRayScene& scene, const mjData* d) {
  for (int i = 0; i < scene.scene.body_count(); ++i) {
    scene.scene.set_pose(i, body_pose(d, scene.mujoco_body[static_cast<std::size_t>(i)]));
  }
  scene.scene.commit();
}

}  // namespace ohprl::safety
