// Move Sand Bag: grasp the soft bag, carry it and set it down inside the bin.
#include <cmath>

#include "systems/tasks/move_sandbag/expert.h"
#include "systems/tasks/move_sandbag/judge.h"
#include "systems/tasks/move_sandbag/reset.h"
#include "systems/tasks/move_sandbag/scene.h"
#include "systems/tasks/task.h"

namespace ohprl {
namespace {

class MoveSandbag final : public Task {
 public:
  std::string name() const override { return "move_sandbag"; }
  std::string description() const override { return "carry the sand bag into the bin"; }
  std::string scene() const override { return "tasks/move_sandbag.xml"; }
  void register_systems(SystemRegistry& r) const override {
    r.add<MoveSandbagJudge>("move_sandbag_judge", "bag resting in the bin, bag dropped");
    r.add<MoveSandbagReset>("move_sandbag_reset", "arm home, bag and bin at random spots");
    r.add<MoveSandbagExpert>("move_sandbag_expert", "scripted grasp, carry, place");
  }
  // the vertical plane through the bag and the bin: the carry runs along it
  FieldPlane field_plane(const mjModel* m, const mjData* d) const override {
    const task::SandbagIndex bag = task::index_sandbag(m);
    const mjtNum* at = d->xpos + 3 * bag.bag.body;
    const mjtNum* bin = d->mocap_pos + 3 * bag.bin_mocap;
    const double dx = bin[0] - at[0], dy = bin[1] - at[1], apart = std::hypot(dx, dy);
    FieldPlane plane;
    plane.origin = {0.5 * (at[0] + bin[0]), 0.5 * (at[1] + bin[1]), 0.0};
    plane.axis = apart > 1e-6 ? std::array<double, 2>{dx / apart, dy / apart}
                              : std::array<double, 2>{1.0, 0.0};
    plane.half_width = std::max(0.2, 0.5 * apart + 0.1);
    plane.height = 0.3;
    plane.title = "vertical plane through the bag and the bin";
    plane.horizontal_label = "gripper along bag -> bin (m)";
    plane.outlines = {outline_in_plane(m, d, {bag.bag.body}, plane, "bag"),
                      outline_in_plane(m, d, {bag.bin_body}, plane, "bin")};
    return plane;
  }
};

}  // namespace

std::unique_ptr<const Task> make_move_sandbag_task() {
  return std::make_unique<MoveSandbag>();
}

}  // namespace ohprl
