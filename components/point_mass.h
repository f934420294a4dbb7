// Components of the point-mass reaching demo: a 2-D mass pushed toward a target. The demo is the
// smallest full pipeline (sense, decide, act, judge, record); it exercises the engine before the
// MuJoCo tasks exist, and the tests use it as a fixture.
#pragma once

#include "engine/core/data_registry.h"

namespace ohprl {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct PointMass {
  OHPRL_COMPONENT(PointMass);
  Vec2 position;
  Vec2 velocity;
};

struct ReachTarget {
  OHPRL_COMPONENT(ReachTarget);
  Vec2 position;
};

/// What the policy sees: the target relative to the mass, and the mass's velocity.
struct ReachObservation {
  OHPRL_COMPONENT(ReachObservation);
  Vec2 offset;
  Vec2 velocity;
};

struct PointMassCommand {
  OHPRL_COMPONENT(PointMassCommand);
  Vec2 accel;
};

}  // namespace ohprl
