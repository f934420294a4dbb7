// The object-state sensor and the observation builder alone on synthetic components.
#include "systems/sensors/observation_builder.h"

#include <gtest/gtest.h>

#include "systems/learn/demonstrations.h"

#include "components/arm.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/errors.h"
#include "systems/sensors/body_state_sensor.h"
#include "tests/systems/tasks/scene_fixture.h"

namespace ohprl::testing {
namespace {

TEST(ObservationBuilder, ConcatenatesTheNamedFeaturesInOrderWithAFixedLayout) {
  ObservationBuilder::Params p;
  p.features = {"gripper_width", "tcp_position", "object1_position", "goal_position"};
  auto h = SystemHarness::of<ObservationBuilder>(p, 2);
  const ObservationLayout& layout = h.resource<ObservationLayout>();
  ASSERT_EQ(layout.size, 10u);
  ASSERT_EQ(layout.features.size(), 4u);
  EXPECT_EQ(layout.features[2].name, "object1_position");
  EXPECT_EQ(layout.features[2].offset, 4u);
  EXPECT_EQ(h.component<Observation>(1).values.size(), 10u);

  h.component<GripperState>(1).width = 0.07;
  h.component<TcpState>(1).position = {0.4, -0.1, 0.2};
  h.component<ObjectStates>(1).bodies[1].position = {0.5, 0.0, 0.08};
  h.component<TaskLayout>(1).goal = {0.6, 0.2, 0.0};
  const double* before = h.component<Observation>(1).values.data();
  h.run();
  const std::vector<double>& o = h.component<Observation>(1).values;
  EXPECT_EQ(o.data(), before) << "no reallocation per tick";
  const std::vector<double> expected = {0.07, 0.4, -0.1, 0.2, 0.5, 0.0, 0.08, 0.6, 0.2, 0.0};
  EXPECT_EQ(o, expected);
  EXPECT_EQ(h.component<Observation>(0).values, std::vector<double>(10, 0.0));
}

TEST(ObservationBuilder, FromTcpFeaturesAreTheTargetMinusTheGripper) {
  ObservationBuilder::Params p;
  p.features = {"object1_from_tcp", "goal_from_tcp"};
  auto h = SystemHarness::of<ObservationBuilder>(p);
  EXPECT_EQ(h.declaration().access(data_id<TcpState>()), Access::read);
  h.component<TcpState>(0).position = {0.4, -0.1, 0.2};
  h.component<ObjectStates>(0).bodies[1].position = {0.5, 0.0, 0.08};
  h.component<TaskLayout>(0).goal = {0.6, 0.2, 0.0};
  h.run();
  const std::vector<double>& o = h.component<Observation>(0).values;
  const std::vector<double> expected = {0.1, 0.1, -0.12, 0.2, 0.3, -0.2};
  ASSERT_EQ(o.size(), expected.size());
  for (std::size_t k = 0; k < o.size(); ++k) EXPECT_NEAR(o[k], expected[k], 1e-12) << k;
}

TEST(ObservationBuilder, DeclaresExactlyTheComponentsItsFeaturesNeed) {
  ObservationBuilder::Params p;
  p.features = {"joint_velocity"};
  auto h = SystemHarness::of<ObservationBuilder>(p);
  EXPECT_EQ(h.declaration().access(data_id<JointState>()), Access::read);
  EXPECT_EQ(h.declaration().access(data_id<TcpState>()), Access::none);
  EXPECT_FALSE(h.world().has<TcpState>());
}

TEST(ObservationBuilder, UnknownOrRepeatedFeaturesAreRejected) {
  try {
    ObservationBuilder({{"tcp_positon"}, {}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'tcp_position'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ObservationBuilder({{"gripper_width", "gripper_width"}, {}}), std::invalid_argument);
  EXPECT_THROW(ObservationBuilder({{"gripper_width", "tcp_position"}, {0.5}}),
               std::invalid_argument);
}

TEST(ObservationBuilder, ScalesFeaturesAndSaysSoInTheLayout) {
  ObservationBuilder::Params p;
  p.features = {"gripper_width", "flange_force"};
  p.scales = {1.0, 0.1};
  auto h = SystemHarness::of<ObservationBuilder>(p);
  h.component<GripperState>(0).width = 0.04;
  h.component<FlangeWrench>(0).force = {1.0, -2.0, -9.5};
  h.run();
  const std::vector<double>& o = h.component<Observation>(0).values;
  EXPECT_DOUBLE_EQ(o[0], 0.04);
  EXPECT_DOUBLE_EQ(o[3], -0.95);
  EXPECT_DOUBLE_EQ(h.resource<ObservationLayout>().features[1].scale, 0.1);
  // recorded data says it was scaled, so a file of unscaled observations is refused
  EXPECT_EQ(learn::describe_layout(h.resource<ObservationLayout>()),
            "gripper_width:1,flange_force:3*0.1");
}

TEST(BodyStateSensor, ReadsPoseAndTwistOfTheNamedBodies) {
  BodyStateSensor::Params p;
  p.bodies = {"ball"};
  auto h = harness_on_scene<BodyStateSensor>("tasks/push_ball.xml", p);
  const mjModel* m = h->resource<MujocoScene>().model.get();
  mjData* d = h->component<SimState>(0).data.get();
  const int ball = mj_name2id(m, mjOBJ_BODY, "ball");
  const int dof = m->jnt_dofadr[m->body_jntadr[ball]];
  d->qvel[dof] = 0.3;  // free joint: linear velocity first, world frame
  mj_forward(m, d);
  h->run();
  const ObjectStates& s = h->component<ObjectStates>(0);
  EXPECT_EQ(s.count, 1);
  EXPECT_DOUBLE_EQ(s.bodies[0].position[0], d->xpos[3 * ball]);
  EXPECT_NEAR(s.bodies[0].linear_velocity[0], 0.3, 1e-12);
}

TEST(BodyStateSensor, ABodyTheSceneLacksFailsWhenTheWorldIsBuilt) {
  BodyStateSensor::Params p;
  p.bodies = {"ball", "unicorn"};
  try {
    auto h = harness_on_scene<BodyStateSensor>("tasks/push_ball.xml", p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(e.message().find("no body named 'unicorn'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ohprl::testing
