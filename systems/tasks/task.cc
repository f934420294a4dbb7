#include "systems/tasks/task.h"

#include <algorithm>
#include <cmath>

namespace ohprl {

const Task* find_task(const std::string& name) {
  for (const auto& task : builtin_tasks()) {
    if (task->name() == name) return task.get();
  }
  return nullptr;
}

FieldRect outline_in_plane(const mjModel* m, const mjData* d, const std::vector<int>& bodies,
                           const FieldPlane& plane, const std::string& label) {
  const auto attached = [&](int body) {
    for (int b = body; b > 0; b = m->body_parentid[b]) {
      if (std::find(bodies.begin(), bodies.end(), b) != bodies.end()) return true;
    }
    return false;
  };
  FieldRect r{1e9, -1e9, 1e9, -1e9, label};
  for (int g = 0; g < m->ngeom; ++g) {
    if (!attached(m->geom_bodyid[g])) continue;
    const mjtNum* size = m->geom_size + 3 * g;
    double across = m->geom_rbound[g], up = m->geom_rbound[g];  // the bounding sphere by default
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        across = up = size[0];
        break;
      case mjGEOM_CYLINDER:
        across = size[0];
        up = size[1];
        break;
      case mjGEOM_CAPSULE:
        across = size[0];
        up = size[1] + size[0];
        break;
      case mjGEOM_BOX:
        across = std::hypot(size[0], size[1]);
        up = size[2];
        break;
      default:
        break;
    }
    const mjtNum* at = d->geom_xpos + 3 * g;
    const double u = at[0] * plane.axis[0] + at[1] * plane.axis[1];
    r.x_lo = std::min(r.x_lo, u - across);
    r.x_hi = std::max(r.x_hi, u + across);
    r.y_lo = std::min(r.y_lo, at[2] - up);
    r.y_hi = std::max(r.y_hi, at[2] + up);
  }
  return r;
}

}  // namespace ohprl
