// The Embree scene of a MuJoCo model against MuJoCo's own mj_ray, on the task scenes and after
// the bodies move: distances agree within 1 mm.
#include "systems/safety/mujoco_ray_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/random.h"
#include "systems/sim/mujoco_scene.h"

namespace ohprl::safety {
namespace {

struct Scene {
  std::shared_ptr<mjModel> model;
  mjData* data;
  explicit Scene(const std::string& file) : model(load_scene(resolve_asset(file))) {
    data = mj_makeData(model.get());
    mj_forward(model.get(), data);
  }
  ~Scene() { mj_deleteData(data); }
};

// Triangulated round geoms lie up to ~0.15 mm inside the true surface (64 segments, r = 6 cm, caps
// included); along a ray that error grows as 1 / cos(incidence), so rays within 76 degrees of
// grazing (|cos| < 0.25) are left out of the distance check. A ray that grazes a silhouette can
// hit the true geom and pass its polygon (or the reverse) and go on to another geom: such
// silhouette rays are counted and must stay rare.
constexpr double kMinIncidenceCosine = 0.25;

struct Agreement {
  int rays = 0, both_hit = 0, grazing = 0, silhouette = 0;
  double worst = 0;
};

// rays from points over the table toward random geoms' centres (so most hit something solidly)
Agreement compare(const mjModel* m, const mjData* d, EntityRayScene& scene, std::uint64_t seed) {
  RandomStream rng(seed);
  Agreement a;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d origin(rng.uniform(0.2, 0.9), rng.uniform(-0.4, 0.4),
                                 rng.uniform(0.05, 0.8));
    const int g = static_cast<int>(rng.uniform() * m->ngeom) % m->ngeom;
    Eigen::Vector3d target(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    target += Eigen::Vector3d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01),
                              rng.uniform(-0.01, 0.01));
    const Eigen::Vector3d dir = (target - origin).normalized();
    if (!dir.allFinite()) continue;
    int geom = -1;
    const mjtNum mj = mj_ray(m, d, origin.data(), dir.data(), nullptr, 1, -1, &geom);
    const geometry::RayHit hit = scene.scene.cast(origin.cast<float>(), dir.cast<float>(), 5.0f);
    ++a.rays;
    const bool mj_hit = mj >= 0 && mj < 5.0;
    if (hit.hit() && std::abs(hit.normal.dot(dir.cast<float>())) < kMinIncidenceCosine) {
      ++a.grazing;
      continue;
    }
    if (mj_hit != hit.hit() || (mj_hit && geom != hit.part)) {
      ++a.silhouette;
      continue;
    }
    if (!mj_hit) continue;
    ++a.both_hit;
    a.worst = std::max(a.worst, std::abs(mj - static_cast<double>(hit.distance)));
  }
  return a;
}

unsigned everything(int) {
  return ray_mask::kAll;
}

class RaySceneAgreesWithMjRay : public ::testing::TestWithParam<const char*> {};

TEST_P(RaySceneAgreesWithMjRay, WithinOneMillimetre) {
  install_mujoco_handlers();
  Scene s(GetParam());
  EntityRayScene scene = build_ray_scene(s.model.get(), s.data, everything);
  const Agreement a = compare(s.model.get(), s.data, scene, 1);
  EXPECT_GT(a.both_hit, a.rays * 8 / 10) << a.grazing << " grazing";
  EXPECT_LE(a.silhouette, a.rays / 100) << "another geom, or a hit where the other missed";
  EXPECT_LT(a.worst, 1e-3) << a.both_hit << " rays";
}

INSTANTIATE_TEST_SUITE_P(TaskScenes, RaySceneAgreesWithMjRay,
                         ::testing::Values("tasks/press_bell.xml", "tasks/push_ball.xml",
                                           "tasks/move_sandbag.xml"));

TEST(RayScene, FollowsBodiesThatMove) {
  install_mujoco_handlers();
  Scene s("tasks/press_bell.xml");
  EntityRayScene scene = build_ray_scene(s.model.get(), s.data, everything);
  // move the arm and the bell, then compare again
  for (int j = 0; j < s.model->nq && j < 7; ++j) s.data->qpos[j] += 0.3;
  const int bell = mj_name2id(s.model.get(), mjOBJ_JOINT, "bell");
  s.data->qpos[s.model->jnt_qposadr[bell]] += 0.1;
  mj_forward(s.model.get(), s.data);
  update_ray_scene(scene, s.data);
  const Agreement a = compare(s.model.get(), s.data, scene, 2);
  EXPECT_LT(a.worst, 1e-3);
  EXPECT_LE(a.silhouette, a.rays / 100);
}

TEST(RayScene, PacketsOfSixteenGiveTheSingleRayAnswers) {
  install_mujoco_handlers();
  Scene s("tasks/press_bell.xml");
  EntityRayScene scene = build_ray_scene(s.model.get(), s.data, everything);
  RandomStream rng(3);
  geometry::RayPacket16 packet;
  for (std::size_t i = 0; i < 16; ++i) {
    const Eigen::Vector3f dir =
        Eigen::Vector3f(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)),
                        float(rng.uniform(-1, -0.2)))
            .normalized();
    packet.ox[i] = 0.5f;
    packet.oy[i] = 0.0f;
    packet.oz[i] = 0.6f;
    packet.dx[i] = dir.x();
    packet.dy[i] = dir.y();
    packet.dz[i] = dir.z();
    packet.max_distance[i] = 3.0f;
    packet.active[i] = i != 5;
  }
  std::array<geometry::RayHit, 16> hits;
  scene.scene.cast16(packet, ray_mask::kAll, hits);
  for (std::size_t i = 0; i < 16; ++i) {
    if (i == 5) {
      EXPECT_FALSE(hits[i].hit());
      continue;
    }
    const geometry::RayHit one = scene.scene.cast({packet.ox[i], packet.oy[i], packet.oz[i]},
                                                  {packet.dx[i], packet.dy[i], packet.dz[i]}, 3.0f);
    ASSERT_EQ(hits[i].hit(), one.hit());
    if (!one.hit()) continue;
    EXPECT_FLOAT_EQ(hits[i].distance, one.distance);
    EXPECT_EQ(hits[i].part, one.part);
  }
}

TEST(RayScene, MasksHideBodies) {
  install_mujoco_handlers();
  Scene s("tasks/press_bell.xml");
  const int bell = mj_name2id(s.model.get(), mjOBJ_BODY, "bell");
  EntityRayScene scene = build_ray_scene(s.model.get(), s.data, [&](int body) {
    const bool handled = body == bell || s.model->body_parentid[body] == bell;
    return handled ? ray_mask::kHandled : ray_mask::kMapped;
  });
  const Eigen::Vector3f above(float(s.data->xpos[3 * bell]), float(s.data->xpos[3 * bell + 1]),
                              0.5f);
  const geometry::RayHit all = scene.scene.cast(above, {0, 0, -1}, 2.0f, ray_mask::kAll);
  const geometry::RayHit mapped = scene.scene.cast(above, {0, 0, -1}, 2.0f, ray_mask::kMapped);
  ASSERT_TRUE(all.hit());
  ASSERT_TRUE(mapped.hit());
  EXPECT_EQ(scene.mujoco_body[static_cast<std::size_t>(all.body)], bell + 1);  // the button
  EXPECT_GT(mapped.distance, all.distance + 0.05f);  // through the bell to the table
}

}  // namespace
}  // namespace ohprl::safety
