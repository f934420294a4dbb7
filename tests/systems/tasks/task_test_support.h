// Running the real task pipelines in tests, with a scripted policy that visits waypoints.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "components/arm.h"
#include "components/episode.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"
#include "systems/tasks/task_common.h"

namespace ohprl::testing {

/// Moves the TCP through waypoints (x, y, z, gripper), `steps_per_waypoint` control steps each,
/// pointing down; after the last one it holds there.
class ScriptedWaypoints final : public System {
 public:
  struct Params {
    std::vector<double> waypoints;  // 4 numbers each
    std::int64_t steps_per_waypoint = 10;
    double gain = 0.6;
    template <class V>
    void visit(V& v) {
      v("waypoints", waypoints, Spec("x, y, z, gripper per waypoint"));
      v("steps_per_waypoint", steps_per_waypoint, Spec("steps at each").min(1));
      v("gain", gain, Spec("fraction of the error per step").above(0));
    }
  };
  explicit ScriptedWaypoints(Params p) : params_(std::move(p)) {}
  void declare(Declaration& d) const override {
    d.in_phase(Phase::decide).read<TcpState>().read<EpisodeClock>().write<PolicyAction>();
  }
  void run(SystemContext& c) const override {
    const auto tcps = c.read<TcpState>();
    const auto clocks = c.read<EpisodeClock>();
    const auto actions = c.write<PolicyAction>();
    const std::size_t count = params_.waypoints.size() / 4;
    for (Entity e = 0; e < c.entities(); ++e) {
      const std::size_t i = std::min<std::size_t>(
          static_cast<std::size_t>(clocks[e].step / params_.steps_per_waypoint), count - 1);
      const double* w = &params_.waypoints[4 * i];
      actions[e].action = task::move_toward(tcps[e], {w[0], w[1], w[2]}, 0.0, w[3], params_.gain);
    }
  }

 private:
  Params params_;
};

inline const SystemRegistry& task_test_registry() {
  static const SystemRegistry registry = [] {
    SystemRegistry r;
    register_builtin_systems(r);
    r.add<ScriptedWaypoints>("scripted_waypoints", "test policy through waypoints");
    return r;
  }();
  return registry;
}

/// Press Bell's variant with the bell at (0.5, 0), the arm exactly at home and the scripted
/// waypoint policy; more systems can follow (the text ends inside `systems:`).
inline std::string press_bell_script(const std::string& waypoints, int steps_per_waypoint = 12) {
  return "run: {policy: script}\n"
         "policies:\n"
         "  script:\n"
         "    type: scripted_waypoints\n"
         "    params: {steps_per_waypoint: " +
         std::to_string(steps_per_waypoint) + ", waypoints: [" + waypoints +
         "]}\n"
         "systems:\n"
         "  - name: reset\n"
         "    params: {x_range: [0.5, 0.5], y_range: [0.0, 0.0], arm_jitter: 0.0}\n";
}

/// Loads pipelines/tasks/<task>.yaml with `extra` YAML merged over it (a variant file).
inline Pipeline task_pipeline(const std::string& task, const std::string& extra,
                              const std::vector<ConfigOverride>& overrides = {}) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ohprl-task-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / (task + "-variant.yaml");
  std::ofstream(file) << "include: " << OHPRL_SOURCE_DIR << "/pipelines/tasks/" << task << ".yaml\n"
                      << extra;
  Pipeline p = load_pipeline(file.string(), task_test_registry(), overrides);
  fs::remove_all(dir);
  return p;
}

/// Runs until the first episode of entity 0 ends (or `max_ticks`); returns how it ended.
struct FirstEpisode {
  TaskEvent event = TaskEvent::none;
  std::int64_t steps = 0;
};

inline FirstEpisode run_first_episode(PipelineRun& run, std::uint64_t max_ticks = 200) {
  FirstEpisode out;
  for (std::uint64_t t = 0; t < max_ticks; ++t) {
    run.run(1);
    const auto& log = run.world().resource<EpisodeLog>().records;
    if (!log.empty()) {
      out.steps = log.front().length;
      out.event = log.front().event;
      return out;
    }
  }
  return out;
}

}  // namespace ohprl::testing
