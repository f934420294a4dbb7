// A task behind one interface: its scene, its systems (the judge, the reset, the scripted
// expert) and the vertical plane its beta field is drawn in. Each task is one folder,
// systems/tasks/<name>/, whose task.cc defines make_<name>_task(); CMake finds the folders and
// writes the list builtin_tasks() returns, so adding a task adds no line elsewhere. A pipeline
// names its task with `task: <name>` (pipelines/tasks/<name>.yaml).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "engine/pipeline/system_registry.h"
#include "engine/plot/field_plot.h"

namespace ohprl {

/// Where the beta field is drawn: the vertical plane through `origin` along the horizontal unit
/// `axis`, `half_width` either side and from the table up to `height`; the task's objects in it.
struct FieldPlane {
  std::array<double, 3> origin{};  // on the table
  std::array<double, 2> axis{1.0, 0.0};
  double half_width = 0.2;
  double height = 0.3;
  std::string title;             // "vertical plane through the bell"
  std::string horizontal_label;  // "gripper x (m)"
  /// Outlines in plane coordinates: horizontal = origin . axis + the offset along the axis.
  std::vector<FieldRect> outlines;
  /// The horizontal plane coordinate of the plane's centre.
  [[nodiscard]] double centre() const { return origin[0] * axis[0] + origin[1] * axis[1]; }
};

class Task {
 public:
  virtual ~Task() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// One line for listings.
  [[nodiscard]] virtual std::string description() const = 0;
  /// The MJCF scene under assets/ (assets/tasks/<name>.xml, beside the arm and table it includes).
  [[nodiscard]] virtual std::string scene() const = 0;
  /// Its judge, reset and expert system types.
  virtual void register_systems(SystemRegistry& registry) const = 0;
  /// The beta field's plane for the scene in state `data` (a reset, arm at rest).
  [[nodiscard]] virtual FieldPlane field_plane(const mjModel* model, const mjData* data) const = 0;
};

/// Every task folder's task, by name (the list CMake writes from systems/tasks/*/task.cc).
[[nodiscard]] const std::vector<std::unique_ptr<const Task>>& builtin_tasks();
/// The task named `name`, or null.
[[nodiscard]] const Task* find_task(const std::string& name);

/// The outline of `bodies` and everything attached below them, from their geoms' extents, in the
/// plane's coordinates (for FieldPlane::outlines).
[[nodiscard]] FieldRect outline_in_plane(const mjModel* model, const mjData* data,
                                         const std::vector<int>& bodies, const FieldPlane& plane,
                                         const std::string& label);

}  // namespace ohprl
