#include "systems/safety/unsafe_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/arm.h"
#include "components/operator.h"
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
  for (std::size_t i = 0; i < p.gripper_points.size(); ++i) {
    const double radius = p.gripper_radii[i];
    std::uint8_t label = UnsafeGrid::kSafe;
    const double d =
        grid.clearance(tcp + p.gripper_points[i] * back, radius + best.clearance, &label) - radius;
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
  if (params_.gripper_points.empty())
    throw std::invalid_argument("gripper_points lists at least one point");
  if (params_.gripper_radii.size() != params_.gripper_points.size()) {
    throw std::invalid_argument("gripper_radii needs one radius per gripper point");
  }
  for (double r : params_.gripper_radii) {
    if (r < 0) throw std::invalid_argument("gripper_radii must not be negative");
  }
}

void UnsafeCheck::run(SystemContext& context, const View& data) const {
  const auto actions = data.get<PolicyAction>();
  const auto tcps = data.get<TcpState>();
  const WorkspaceMaps& maps = data.get<WorkspaceMaps>();
  const double max_step = data.get<ActionScale>().position;
  const WorkspaceBox& box = data.get<WorkspaceBox>();
  const Eigen::Vector3d low(box.low[0], box.low[1], box.low[2]);
  const Eigen::Vector3d high(box.high[0], box.high[1], box.high[2]);
  const auto statuses = data.get<SafetyStatus>();
  context.for_each_entity([&](Entity e) {
    const UnsafeGrid& grid = maps.entities[e].unsafe;
    const TcpState& tcp = tcps[e];
    const Eigen::Vector3d position(tcp.position[0], tcp.position[1], tcp.position[2]);
    const Eigen::Quaterniond q(tcp.orientation[0], tcp.orientation[1], tcp.orientation[2],
                               tcp.orientation[3]);
    const Eigen::Vector3d back =
        -(q * Eigen::Vector3d::UnitZ());  // the TCP's z points out of the hand
    Eigen::Vector3d step(actions[e].action.delta_position[0], actions[e].action.delta_position[1],
                         actions[e].action.delta_position[2]);
    if (step.norm() > max_step) step *= max_step / step.norm();
    SafetyStatus s;
    const Contact now = gripper_clearance(grid, position, back, params_, params_.max_clearance);
    s.clearance = now.clearance;
    if (now.label != UnsafeGrid::kSafe && now.clearance <= 0.0) {
      s.steps_to_violation = 0;
      set_reason(s, now.label);
    } else if (const double length = step.norm(); length > 0.0) {
      // sphere tracing along the repeated step: nothing unsafe lies within the clearance c of
      // the gripper, so it can advance by c (at least half a voxel) without entering
      const double horizon = params_.horizon, min_advance = 0.5 * grid.resolution();
      double t = 0.0, c = now.clearance;
      while (true) {
        t += std::max(c, min_advance) / length;
        if (t > horizon) break;
        const double rest = (horizon - t) * length + min_advance;
        const Eigen::Vector3d at_tcp = (position + t * step).cwiseMax(low).cwiseMin(high);
        const Contact at = gripper_clearance(grid, at_tcp, back, params_, rest);
        if (at.label == UnsafeGrid::kSafe) break;  // nothing within the rest of the path
        if (at.clearance <= 0.0) {
          s.steps_to_violation = static_cast<int>(std::ceil(t - 1e-9));
          set_reason(s, at.label);
          break;
        }
        c = at.clearance;
      }
    }
    s.unsafe = s.steps_to_violation == 0 || s.steps_to_violation == 1;
    s.imminent = s.steps_to_violation > 1;
    statuses[e] = s;
  });
}

}  // namespace ohprl
