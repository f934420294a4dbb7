#include "systems/demo/point_mass_dynamics.h"

#include "components/point_mass.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

// one axis: integrate, then stop at a wall
void step_axis(double accel, double dt, double damping, double wall, double& position,
               double& velocity) {
  velocity += (accel - damping * velocity) * dt;
  position += velocity * dt;
  if (position > wall || position < -wall) {
    position = position > wall ? wall : -wall;
    velocity = 0.0;
  }
}

}  // namespace

void PointMassDynamics::run(SystemContext& context, const View& data) const {
  const auto commands = data.get<PointMassCommand>();
  const auto masses = data.get<PointMass>();
  context.for_each_entity([&](Entity e) {
    PointMass& m = masses[e];
    const Vec2& a = commands[e].accel;
    step_axis(a.x, params_.dt, params_.damping, params_.arena_half_size, m.position.x,
              m.velocity.x);
    step_axis(a.y, params_.dt, params_.damping, params_.arena_half_size, m.position.y,
              m.velocity.y);
  });
}

}  // namespace ohprl
