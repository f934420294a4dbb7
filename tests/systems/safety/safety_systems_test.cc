// Each safety system alone on hand-set components: the Embree scene follows the MuJoCo bodies
// and masks them, the depth camera's points lie where mj_ray finds the surfaces, the map turns
// scans and volumes into labels, and the unsafe check's verdicts on a known obstacle.
#include <gtest/gtest.h>

#include <cmath>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/safety.h"
#include "systems/safety/depth_camera.h"
#include "systems/safety/mujoco_ray_scene.h"
#include "systems/safety/ray_scene_update.h"
#include "systems/safety/unsafe_check.h"
#include "systems/safety/workspace_map.h"
#include "tests/systems/tasks/scene_fixture.h"

namespace ohprl::testing {
namespace {

using geometry::UnsafeGrid;

double mj_distance(const mjModel* m, const mjData* d, const Eigen::Vector3d& from,
                   const Eigen::Vector3d& dir) {
  int geom = -1;
  return mj_ray(m, d, from.data(), dir.data(), nullptr, 1, -1, &geom);
}

TEST(RaySceneSystem, FollowsTheBodiesAndMasksTheArmAndHandledBodies) {
  RaySceneUpdate::Params p;
  p.handled_bodies = {"bell"};
  auto h = harness_on_scene<RaySceneUpdate>("tasks/press_bell.xml", p);
  const mjModel* m = h->resource<MujocoScene>().model.get();
  mjData* d = h->component<SimState>(0).data.get();
  const int joint = mj_name2id(m, mjOBJ_JOINT, "bell");
  d->qpos[m->jnt_qposadr[joint]] = 0.62;  // move the bell after the scene was built
  d->qpos[m->jnt_qposadr[joint] + 1] = 0.1;
  mj_forward(m, d);
  h->run();
  const geometry::RayScene& scene = h->resource<RayScenes>().entities[0].scene;
  const Eigen::Vector3d above(0.62, 0.1, 0.4), down(0, 0, -1);
  const geometry::RayHit all = scene.cast(above.cast<float>(), down.cast<float>(), 2.0f);
  ASSERT_TRUE(all.hit());
  EXPECT_NEAR(all.distance, mj_distance(m, d, above, down), 1e-3);  // the bell where it is now
  const geometry::RayHit mapped =
      scene.cast(above.cast<float>(), down.cast<float>(), 2.0f, ray_mask::kMapped);
  EXPECT_NEAR(mapped.distance, 0.4f, 1e-3f);  // handled: through the bell to the table
  // the hand, seen only with the robot's mask
  const int hand = mj_name2id(m, mjOBJ_BODY, "hand");
  const Eigen::Vector3d hand_at(d->xpos[3 * hand], d->xpos[3 * hand + 1], d->xpos[3 * hand + 2]);
  const Eigen::Vector3d from = hand_at + Eigen::Vector3d(0, 0, 0.3);
  EXPECT_TRUE(scene.cast(from.cast<float>(), down.cast<float>(), 0.35f, ray_mask::kRobot).hit());
  const geometry::RayHit no_arm =
      scene.cast(from.cast<float>(), down.cast<float>(), 2.0f, ray_mask::kMapped);
  EXPECT_NEAR(no_arm.distance, from.z(), 1e-3);  // straight through the arm to the table top
}

// a harness world with the scene, its Embree scene and the clock of an episode's first step
std::function<void(World&)> scene_with_rays(const std::string& file) {
  return [file](World& w) {
    with_scene(file)(w);
    const MujocoScene& s = w.resource<MujocoScene>();
    RayScenes& rays = w.emplace_resource<RayScenes>();
    rays.entities.push_back(safety::build_ray_scene(
        s.model.get(), w.components<SimState>()[0].data.get(), [&](int body) {
          return is_arm_body(s.model.get(), body, s.robot.arm_root) ? ray_mask::kRobot
                                                                    : ray_mask::kMapped;
        }));
  };
}

TEST(DepthCameraSystem, PointsLieOnTheSurfacesMjRayFindsAndScansKeepTheirPeriod) {
  DepthCamera::Params p;
  p.cameras = {{"front", 16, 12}};
  p.period = 4;
  p.max_range = 3.0;  // the front camera stands 1.5 m from the bell
  SystemHarness h(std::make_shared<const DepthCamera>(p), 1, 0, "camera",
                  scene_with_rays("tasks/press_bell.xml"));
  h.run();  // tick 0, step 0
  const DepthScan& scan = h.component<DepthScans>(0).cameras[0];
  ASSERT_GT(scan.points.size(), 50u);
  EXPECT_EQ(scan.tick, 0u);
  const mjModel* m = h.resource<MujocoScene>().model.get();
  const mjData* d = h.component<SimState>(0).data.get();
  int checked = 0;
  for (std::size_t i = 0; i < scan.points.size(); i += 7) {
    const Eigen::Vector3d o = scan.origin.cast<double>(), to = scan.points[i].cast<double>();
    const Eigen::Vector3d dir = (to - o).normalized();
    const double mj = mj_distance(m, d, o, dir);
    if (mj < 0) continue;  // only the arm (masked here) would be missing
    EXPECT_NEAR((to - o).norm(), mj, 2e-3) << i;
    ++checked;
  }
  EXPECT_GT(checked, 5);
  for (int t = 1; t <= 4; ++t) {
    h.component<EpisodeClock>(0).step = t;
    h.run();
  }
  EXPECT_EQ(h.component<DepthScans>(0).cameras[0].tick, 4u);  // not on ticks 1..3, again on 4
}

TEST(WorkspaceMapSystem, ScansVolumesAndAllowedRegionsBecomeLabels) {
  WorkspaceMapUpdate::Params p;
  p.update_period = 0;
  p.bounds_low = {0.2, -0.45, -0.02};  // the table's top voxels
  p.keep_out = {{"block", "", "box", {0.6, 0.2, 0.05}, {0.03, 0.03, 0.05}, 0, 0, 0, 0}};
  p.allowed = {{"gap", "", "cylinder", {0.35, -0.1, 0.0}, {0, 0, 0}, 0.03, 0.0, -0.05, 0.3}};
  SystemHarness h(std::make_shared<const WorkspaceMapUpdate>(p), 1, 0, "map",
                  with_scene("tasks/press_bell.xml"));
  // a scan of a patch of table seen from above
  DepthScan scan;
  scan.origin = {0.4f, 0.0f, 0.6f};
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j)
      scan.points.emplace_back(0.3f + 0.01f * i, -0.1f + 0.01f * j, -0.001f);
  }
  h.component<DepthScans>(0).cameras = {scan};
  h.run();  // step 0: a fresh map
  const WorkspaceMap& map = h.resource<WorkspaceMaps>().entities[0];
  EXPECT_TRUE(map.occupancy.occupied({0.4, 0.0, -0.005}));
  EXPECT_FALSE(map.occupancy.occupied({0.4, 0.0, 0.2}));
  EXPECT_EQ(map.unsafe.label_at({0.4, 0.0, 0.005}), UnsafeGrid::kObstacle);  // inflated 1 cm
  EXPECT_EQ(map.unsafe.label_at({0.4, 0.0, 0.03}), UnsafeGrid::kSafe);
  EXPECT_EQ(map.unsafe.label_at({0.6, 0.2, 0.05}), UnsafeGrid::kFirstKeepOut);
  EXPECT_EQ(map.unsafe.label_at({0.35, -0.1, 0.005}), UnsafeGrid::kSafe);  // allowed over the table
  EXPECT_EQ(map.keep_out_names, std::vector<std::string>{"block"});
  EXPECT_EQ(map.updates, 1);
  h.component<EpisodeClock>(0).step = 1;
  h.run();
  EXPECT_EQ(h.resource<WorkspaceMaps>().entities[0].updates, 1);  // update_period 0: resets only
}

TEST(WorkspaceMapSystem, RefusesAVolumeItCannotPlace) {
  WorkspaceMapUpdate::Params p;
  p.keep_out = {{"flat", "", "cylinder", {0, 0, 0}, {0, 0, 0}, 0.05, 0.0, 0.1, 0.1}};
  EXPECT_THROW(WorkspaceMapUpdate{p}, std::invalid_argument);
}

// a box obstacle (keep-out 0) with its top at z = 0.1, under a TCP pointing down
std::function<void(World&)> box_below(World*& out) {
  return [&out](World& w) {
    out = &w;
    w.emplace_resource<ActionScale>();   // the arbiter's defaults: 5 cm steps,
    w.emplace_resource<WorkspaceBox>();  // a box down to z = 0.005
    const geometry::Bounds bounds{{0.2, -0.3, 0.0}, {0.8, 0.3, 0.4}};
    WorkspaceMaps& maps = w.emplace_resource<WorkspaceMaps>();
    WorkspaceMap map{
        geometry::OccupancyMap(0.01, bounds, 1.0), UnsafeGrid(bounds, 0.01), {"box"}, 0, 0};
    geometry::Volume box;
    box.center = {0.5, 0.0, 0.05};
    box.half_extents = {0.05, 0.05, 0.05};
    map.unsafe.mark(box, UnsafeGrid::kFirstKeepOut);
    maps.entities.push_back(std::move(map));
  };
}

TEST(UnsafeCheckSystem, CountsTheStepsToTheObstacleAlongTheProposedMotion) {
  World* world = nullptr;
  SystemHarness h(std::make_shared<const UnsafeCheck>(UnsafeCheck::Params{}), 1, 0, "check",
                  box_below(world));
  // fingertip sphere r = 1.5 cm touches the box top (0.1) when the TCP is at 0.115; 2 cm steps down
  struct Case {
    double z;
    bool unsafe, imminent;
    int steps;
  };
  for (const Case& c : {Case{0.20, false, false, -1}, Case{0.17, false, true, 3},
                        Case{0.13, true, false, 1}, Case{0.11, true, false, 0}}) {
    TcpState& tcp = h.component<TcpState>(0);
    tcp.position = {0.5, 0.0, c.z};
    tcp.orientation = {0.0, 1.0, 0.0, 0.0};  // pointing down
    h.component<PolicyAction>(0).action = {{0.0, 0.0, -0.02}, {}, 1.0};
    h.run();
    const SafetyStatus& s = h.component<SafetyStatus>(0);
    EXPECT_EQ(s.unsafe, c.unsafe) << c.z;
    EXPECT_EQ(s.imminent, c.imminent) << c.z;
    EXPECT_EQ(s.steps_to_violation, c.steps) << c.z;
    if (c.steps >= 0) {
      EXPECT_EQ(s.reason, SafetyReason::keep_out);
      EXPECT_EQ(s.keep_out, 0);
    }
    EXPECT_NEAR(s.clearance, std::max(0.0, c.z - 0.015 - 0.1), 1e-9) << c.z;
  }
  // moving away from the box, nothing is flagged however close it is
  h.component<TcpState>(0).position = {0.5, 0.0, 0.12};
  h.component<PolicyAction>(0).action = {{0.0, 0.0, 0.02}, {}, 1.0};
  h.run();
  EXPECT_FALSE(h.component<SafetyStatus>(0).unsafe);
  EXPECT_FALSE(h.component<SafetyStatus>(0).imminent);
}

}  // namespace
}  // namespace ohprl::testing
