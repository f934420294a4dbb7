#include "sessions/beta_field_session.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "components/arm.h"
#include "components/learner.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/plot/field_plot.h"
#include "engine/run/run_loop.h"
#include "sessions/evaluation_session.h"
#include "systems/learn/checkpoint.h"
#include "systems/tasks/task.h"

namespace ohprl::sessions {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// `base` with the gripper at `p`: what it sees from there follows it, velocities are zero
std::vector<double> observation_at(const ObservationLayout& layout,
                                   const ObservationLayout::Feature& tcp,
                                   const std::vector<double>& base, const double tcp_now[3],
                                   const double p[3]) {
  std::vector<double> o = base;
  for (const auto& f : layout.features) {
    const bool from_tcp = ends_with(f.name, "_from_tcp");
    const bool velocity = f.name.find("velocity") != std::string::npos;
    for (std::size_t k = 0; k < f.size; ++k) {
      double& v = o[f.offset + k];
      if (&f == &tcp) v = p[k] * f.scale;
      if (from_tcp) v = (v / f.scale + tcp_now[k] - p[k]) * f.scale;  // the target stays put
      if (velocity) v = 0.0;
    }
  }
  return o;
}

}  // namespace

int beta_field(const BetaFieldRequest& request) {
  const int n = request.resolution;
  if (n < 4 || n > 400) throw UsageError("--resolution: 4 to 400 cells across");
  const Evaluation loaded =
      load_evaluation(request.checkpoint, request.pipeline, request.overrides);
  const Pipeline& pipeline = loaded.pipeline;
  const Task* task = find_task(pipeline.task);
  if (task == nullptr) {
    throw UsageError(loaded.file +
                     ": the pipeline names no task (`task:`), so there is no plane "
                     "to draw the gate in");
  }
  PipelineRun run(pipeline, nullptr);  // built: a reset state, arm at rest, observed
  World& world = run.world();
  learn::load_checkpoint(loaded.checkpoint, world);
  const mjModel* m = world.resource<MujocoScene>().model.get();
  const mjData* d = world.components<SimState>()[0].data.get();
  const FieldPlane plane = task->field_plane(m, d);
  const ObservationLayout& layout = world.resource<ObservationLayout>();
  const std::vector<double> base = world.components<Observation>()[0].values;
  const auto tcp = std::find_if(layout.features.begin(), layout.features.end(),
                                [](const auto& f) { return f.name == "tcp_position"; });
  if (tcp == layout.features.end()) {
    throw UsageError(loaded.file + ": the observation has no tcp_position to move");
  }
  double tcp_now[3];
  for (int k = 0; k < 3; ++k)
    tcp_now[k] = base[tcp->offset + static_cast<std::size_t>(k)] / tcp->scale;

  // one observation per cell: the gripper moved there in the plane, at rest
  FieldSpec spec;
  spec.x_lo = plane.centre() - plane.half_width;
  spec.x_hi = plane.centre() + plane.half_width;
  spec.y_lo = 0.0;
  spec.y_hi = plane.height;
  const auto cell_u = [&](int c) { return spec.x_lo + (c + 0.5) * (spec.x_hi - spec.x_lo) / n; };
  const auto cell_z = [&](int r) { return spec.y_lo + (r + 0.5) * (spec.y_hi - spec.y_lo) / n; };
  const auto columns = static_cast<Eigen::Index>(n) * n;
  nn::Matrix<float> obs(static_cast<Eigen::Index>(layout.size), columns);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double along = cell_u(c) - plane.centre();
      const double p[3] = {plane.origin[0] + along * plane.axis[0],
                           plane.origin[1] + along * plane.axis[1], cell_z(r)};
      const std::vector<double> o = observation_at(layout, *tcp, base, tcp_now, p);
      const Eigen::Index col = static_cast<Eigen::Index>(r) * n + c;
      for (std::size_t k = 0; k < o.size(); ++k) {
        obs(static_cast<Eigen::Index>(k), col) = static_cast<float>(o[k]);
      }
    }
  }
  const GateNetwork& gate = world.resource<GateNetwork>();
  nn::GateTape<float> tape;
  gate.gate.forward(gate.params, obs, tape);
  std::vector<std::vector<double>> values(static_cast<std::size_t>(n),
                                          std::vector<double>(static_cast<std::size_t>(n)));
  std::ostringstream csv;
  csv << "u,z,beta\n";
  double lo = 1, hi = 0;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double b = tape.beta(0, static_cast<Eigen::Index>(r) * n + c);
      values[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = b;
      lo = std::min(lo, b);
      hi = std::max(hi, b);
      csv << cell_u(c) << ',' << cell_z(r) << ',' << b << '\n';
    }
  }
  spec.title = "Preference gate beta(s), " + plane.title;
  spec.x_label = plane.horizontal_label;
  spec.y_label = "gripper z (m)";
  spec.value_label = "beta";
  spec.cell_pixels = std::max(2, 480 / n);
  write_field_plot(request.png, spec, values, plane.outlines);
  if (!request.csv.empty()) write_file_atomically(request.csv, csv.str());
  std::cout << "beta over " << n << "x" << n << " gripper positions (" << task->name() << ", "
            << plane.title << "): min " << lo << ", max " << hi << "; plot in " << request.png
            << "\n";
  return kExitOk;
}

}  // namespace ohprl::sessions
