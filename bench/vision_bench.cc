// What images cost the acting side (issue 19, goal: render, preprocess and encode three views in
// under 10 ms per step on one core): the rgb_camera system on press_bell with its scripted
// expert, the paper's three views (wrist, front, side), at several sizes, with and without
// shadows, Mesa's software GL on one thread. Medians over rounds interleaved in this one run.
// The encoder is not built yet: what is printed is the render and preprocess share.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "engine/schedule/profiler.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

constexpr int kRounds = 5;
constexpr int kTicksPerRound = 100;

struct Setting {
  int size;
  bool shadows;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// press_bell's task pipeline with an rgb_camera system added
std::string write_pipeline(const std::filesystem::path& dir, const Setting& s) {
  const std::string path =
      (dir / ("cameras_" + std::to_string(s.size) + (s.shadows ? "_shadows" : "") + ".yaml"))
          .string();
  std::ofstream out(path);
  out << "include: " << OHPRL_SOURCE_DIR << "/pipelines/tasks/press_bell.yaml\n"
      << "systems:\n  - name: cameras\n    type: rgb_camera\n"
      << "    params: {cameras: [wrist, front, side], width: " << s.size << ", height: " << s.size
      << ", shadows: " << (s.shadows ? "true" : "false") << "}\n";
  return path;
}

}  // namespace
}  // namespace ohprl

int main() {
  using namespace ohprl;
  ::setenv("LP_NUM_THREADS", "1", 1);  // one core, as the goal says
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ohprl-vision-bench";
  std::filesystem::create_directories(dir);
  const std::vector<Setting> settings = {{64, false}, {96, false}, {128, false}, {128, true}};
  std::vector<Pipeline> pipelines;
  for (const Setting& s : settings) {
    pipelines.push_back(load_pipeline(
        write_pipeline(dir, s), builtin_registry(),
        {{"run.executor", "serial", ""}, {"run.entities", "1", ""}, {"run.policy", "expert", ""}}));
  }
  std::vector<std::vector<double>> camera_ms(settings.size()), physics_ms(settings.size());
  for (int round = 0; round < kRounds; ++round) {
    for (std::size_t k = 0; k < settings.size(); ++k) {
      const Pipeline& p = pipelines[k];
      Profiler profiler(p.schedule->size(), 1);
      PipelineRun run(p, &profiler);
      run.run(kTicksPerRound);
      for (std::size_t i = 0; i < p.schedule->size(); ++i) {
        const SystemEntry& e = p.schedule->entry(i);
        if (e.after_reset) continue;
        if (e.name == "cameras") camera_ms[k].push_back(profiler.system(i).mean_ns() / 1e6);
        if (e.name == "physics") physics_ms[k].push_back(profiler.system(i).mean_ns() / 1e6);
      }
    }
  }
  std::printf(
      "Three camera views (wrist, front, side) on press_bell, render + crop/resize/colour with "
      "OpenCV,\none GL thread, medians of %d rounds of %d steps\n\n%-22s %12s %16s\n",
      kRounds, kTicksPerRound, "setting", "ms per step", "x physics step");
  for (std::size_t k = 0; k < settings.size(); ++k) {
    const double c = median(camera_ms[k]), ph = median(physics_ms[k]);
    std::printf("%3dx%-3d %-14s %12.2f %16.2f\n", settings[k].size, settings[k].size,
                settings[k].shadows ? "with shadows" : "no shadows", c, c / ph);
  }
  const double chosen = median(camera_ms[2]);
  std::printf(
      "\n128x128, no shadows (the default): %.2f ms of the 10 ms budget for render, preprocess "
      "and encode; %.2f ms left for the encoder\n",
      chosen, 10.0 - chosen);
  std::filesystem::remove_all(dir);
  return 0;
}
