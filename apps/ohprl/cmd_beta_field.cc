// ohprl beta-field: the preference gate beta(s) of a Press Bell checkpoint over gripper positions
// in the vertical plane through the bell (the paper's Fig. 6). The state is a reset of the
// run's pipeline, arm at rest; only the gripper's position (and what is seen from it) changes.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/training.h"
#include "components/arm.h"
#include "components/learner.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/plot/field_plot.h"
#include "engine/run/run_loop.h"
#include "systems/learn/checkpoint.h"
#include "systems/tasks/press_bell_scene.h"

namespace ohprl::cli {
namespace {

constexpr double kHalfWidth = 0.2;  // the plane: 20 cm either side of the bell's axis
constexpr double kHeight = 0.3;     // and from the table up to 30 cm

// the bell's (and its button's) extent in x and z, from their geoms
FieldRect bell_outline(const mjModel* m, const mjData* d, const task::BellIndex& bell) {
  FieldRect r{1e9, -1e9, 1e9, -1e9, "bell"};
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if (body != bell.bell.body && body != bell.button_body) continue;
    const mjtNum* size = m->geom_size + 3 * g;
    double half_x = size[0], half_z = size[0];
    if (m->geom_type[g] == mjGEOM_CYLINDER || m->geom_type[g] == mjGEOM_CAPSULE) half_z = size[1];
    if (m->geom_type[g] == mjGEOM_BOX) half_z = size[2];
    const mjtNum* at = d->geom_xpos + 3 * g;
    r.x_lo = std::min(r.x_lo, at[0] - half_x);
    r.x_hi = std::max(r.x_hi, at[0] + half_x);
    r.y_lo = std::min(r.y_lo, at[2] - half_z);
    r.y_hi = std::max(r.y_hi, at[2] + half_z);
  }
  return r;
}

int beta_field(const Args& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE.png is required");
  const auto n = static_cast<int>(args.integer("resolution", 4).value_or(60));
  if (n > 400) throw UsageError("--resolution: at most 400 cells across");
  const CheckpointPipeline loaded = load_evaluation(args);
  const std::string& checkpoint = loaded.checkpoint;
  const std::string& file = loaded.file;
  const Pipeline& pipeline = loaded.pipeline;

  PipelineRun run(pipeline, nullptr);
  World& world = run.world();
  learn::load_checkpoint(checkpoint, world);
  run.run(1);  // a reset state, arm at rest
  const mjModel* m = world.resource<MujocoScene>().model.get();
  task::BellIndex bell;
  try {
    bell = task::index_bell(m);
  } catch (const std::exception&) {
    throw UsageError(file + ": beta-field draws Press Bell's plane, and this pipeline's scene has "
                     "no bell");
  }
  const mjData* d = world.components<SimState>()[0].data.get();
  const ObservationLayout& layout = world.resource<ObservationLayout>();
  const std::vector<double> base = world.components<Observation>()[0].values;
  const auto find = [&](const std::string& name) -> const ObservationLayout::Feature* {
    for (const auto& f : layout.features) {
      if (f.name == name) return &f;
    }
    return nullptr;
  };
  const ObservationLayout::Feature* tcp = find("tcp_position");
  if (tcp == nullptr) throw UsageError(file + ": the observation has no tcp_position to move");
  double tcp_now[3];
  for (int k = 0; k < 3; ++k) tcp_now[k] = base[tcp->offset + static_cast<std::size_t>(k)] / tcp->scale;
  const mjtNum* axis = d->xpos + 3 * bell.bell.body;

  // one observation per cell: the gripper moved there, what it sees moved with it, at rest
  const auto columns = static_cast<Eigen::Index>(n) * n;
  nn::Matrix<float> obs(static_cast<Eigen::Index>(layout.size), columns);
  FieldSpec spec;
  spec.x_lo = axis[0] - kHalfWidth;
  spec.x_hi = axis[0] + kHalfWidth;
  spec.y_lo = 0.0;
  spec.y_hi = kHeight;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double p[3] = {spec.x_lo + (c + 0.5) * (spec.x_hi - spec.x_lo) / n, axis[1],
                           spec.y_lo + (r + 0.5) * (spec.y_hi - spec.y_lo) / n};
      std::vector<double> o = base;
      for (const auto& f : layout.features) {
        const bool from_tcp = f.name.size() > 9 && f.name.compare(f.name.size() - 9, 9, "_from_tcp") == 0;
        const bool velocity = f.name.find("velocity") != std::string::npos;
        for (std::size_t k = 0; k < f.size; ++k) {
          double& v = o[f.offset + k];
          if (&f == tcp) v = p[k] * f.scale;
          if (from_tcp) v = (v / f.scale + tcp_now[k] - p[k]) * f.scale;  // the target stays put
          if (velocity) v = 0.0;
        }
      }
      const Eigen::Index col = static_cast<Eigen::Index>(r) * n + c;
      for (std::size_t k = 0; k < o.size(); ++k) obs(static_cast<Eigen::Index>(k), col) = static_cast<float>(o[k]);
    }
  }
  const LearnerNetworks& net = world.resource<LearnerNetworks>();
  nn::GateTape<float> tape;
  net.gate.forward(net.gate_params, obs, tape);
  std::vector<std::vector<double>> values(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n)));
  std::ostringstream csv;
  csv << "x,z,beta\n";
  double lo = 1, hi = 0;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double b = tape.beta(0, static_cast<Eigen::Index>(r) * n + c);
      values[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = b;
      lo = std::min(lo, b);
      hi = std::max(hi, b);
      csv << spec.x_lo + (c + 0.5) * (spec.x_hi - spec.x_lo) / n << ','
          << spec.y_lo + (r + 0.5) * (spec.y_hi - spec.y_lo) / n << ',' << b << '\n';
    }
  }
  spec.title = "Preference gate beta(s), vertical plane through the bell";
  spec.x_label = "gripper x (m)";
  spec.y_label = "gripper z (m)";
  spec.value_label = "beta";
  spec.cell_pixels = std::max(2, 480 / n);
  write_field_plot(*out, spec, values, {bell_outline(m, d, bell)});
  if (auto path = args.value("csv")) write_file_atomically(*path, csv.str());
  std::cout << "beta over " << n << "x" << n << " gripper positions: min " << lo << ", max " << hi
            << "; plot in " << *out << "\n";
  return kExitOk;
}

}  // namespace

Command beta_field_command() {
  CommandSpec spec;
  spec.name = "beta-field";
  spec.summary = "plot a Press Bell checkpoint's preference gate over gripper positions";
  spec.positionals = {"CHECKPOINT"};
  spec.flags = {{"out", "FILE.png", "where the plot goes (required)"},
                {"csv", "FILE", "also write x,z,beta per cell"},
                {"resolution", "N", "cells across and up (default 60)"},
                {"pipeline", "FILE", "pipeline of the checkpoint (default the run's pipeline.yaml)"},
                {"set", "KEY=VALUE", "override a pipeline key", true}};
  spec.details =
      "Resets the run's pipeline once (arm at rest, the bell where the seed puts it), then\n"
      "evaluates the gate on that state with the gripper moved over the vertical x-z plane\n"
      "through the bell's axis (20 cm either side, table to 30 cm up): velocities zero, the\n"
      "features seen from the gripper (*_from_tcp) following it. Outlines the bell.\n"
      "Example: ohprl beta-field runs/press_bell-20261213-101500/checkpoint.safetensors "
      "--out beta.png";
  return {spec, beta_field};
}

}  // namespace ohprl::cli
