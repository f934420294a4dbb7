#include "systems/safety/unsafe_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/arm.h"
#include "components/safety.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

using geometry::UnsafeGrid;

struct Contact {
  double clearance;
  std::uint8_t label;
};

// the gripper's spheres with the TCP at `tcp`: the nearest unsafe cell to any of them
Contact gripper_clearance(const UnsafeGrid& grid, const Eigen::Vector3d& tcp,
                          const Eigen::Vector3d& back, const UnsafeCheck::Params& p,
                          double max_distance) {
  Contact best{max_distance, UnsafeGrid::kSafe};
  for (double offset : p.gripper_points) {
    std::uint8_t label = UnsafeGrid::kSafe;
    const double d = grid.clearance(tcp + offset * back, p.gripper_radius + best.clearance, &label) -
                     p.gripper_radius;
    if (label != UnsafeGrid::kSafe && d < best.clearance) best = {std::max(d, 0.0), label};
  }
  return best;
}

void set_reason(SafetyStatus& s, std::uint8_t label) {
  if (label == UnsafeGrid::kObstacle) {
    s.reason = SafetyReason::obstacle;
  } else if (label >= UnsafeGrid::kFirstKeepOut) {
    s.reason = SafetyReason::keep_out;
    s.keep_out = label - UnsafeGrid::kFirstKeepOut;
  }
}

}  // namespace

UnsafeCheck::UnsafeCheck(Params params) : params_(std::move(params)) {
  if (params_.gripper_points.empty()) throw std::invalid_argument("gripper_points lists at least one point");
}

void UnsafeCheck::declare(Declaration& d) const {
  d.in_phase(Phase::decide).read<PolicyAction>().read<TcpState>().read<WorkspaceMaps>().write<SafetyStatus>();
}

void UnsafeCheck::run(SystemContext& context) const {
  const auto actions = context.read<PolicyAction>();
  const auto tcps = context.read<TcpState>();
  const WorkspaceMaps& maps = context.read<WorkspaceMaps>();
  const auto statuses = context.write<SafetyStatus>();
  context.for_each_entity([&](Entity e) {
    const UnsafeGrid& grid = maps.entities[e].unsafe;
    const TcpState& tcp = tcps[e];
    const Eigen::Vector3d position(tcp.position[0], tcp.position[1], tcp.position[2]);
    const Eigen::Quaterniond q(tcp.orientation[0], tcp.orientation[1], tcp.orientation[2], tcp.orientation[3]);
    const Eigen::Vector3d back = -(q * Eigen::Vector3d::UnitZ());  // the TCP's z points out of the hand
    const Eigen::Vector3d step(actions[e].action.delta_position[0], actions[e].action.delta_position[1],
                               actions[e].action.delta_position[2]);
    SafetyStatus s;
    const Contact now = gripper_clearance(grid, position, back, params_, params_.max_clearance);
    s.clearance = now.clearance;
    if (now.label != UnsafeGrid::kSafe && now.clearance <= 0.0) {
      s.steps_to_violation = 0;
      set_reason(s, now.label);
    } else {
      // sweep: samples no farther apart than half a voxel
      const double spacing = 0.5 * grid.resolution();
      const int samples = std::max(1, static_cast<int>(std::ceil(step.norm() / spacing)));
      for (int k = 1; k <= params_.horizon && s.steps_to_violation < 0; ++k) {
        for (int i = 1; i <= samples; ++i) {
          const Eigen::Vector3d at = position + (k - 1 + double(i) / samples) * step;
          const Contact c = gripper_clearance(grid, at, back, params_, spacing);
          if (c.label != UnsafeGrid::kSafe && c.clearance <= 0.0) {
            s.steps_to_violation = k;
            set_reason(s, c.label);
            break;
          }
        }
      }
    }
    s.unsafe = s.steps_to_violation == 0 || s.steps_to_violation == 1;
    s.imminent = s.steps_to_violation > 1;
    statuses[e] = s;
  });
}

}  // namespace ohprl
