// vision_probe_frames: writes a pipeline's encoder frames as raw files for tools/vision_probe.py,
// which trains image classifiers outside ohprl (PyTorch) to see what the pictures can tell:
//   vision_probe_frames PIPELINE MODE POLICY SEED STEPS OUT [KEY=VALUE]...
// runs MODE (an encoder_frames mode, with its encoder_frame_recorder) for STEPS ticks on one
// entity and writes OUT.img (each step's pictures, as the recorder keeps them: uint8, camera after
// camera) and OUT.lab (float64 per step: the observation's values, then the detector's success
// 0/1 and the episode's index). KEY=VALUE are pipeline overrides, as --set.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "components/arm.h"
#include "components/episode.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"
#include "systems/vision/encoder_frame_recorder.h"

int main(int argc, char** argv) {
  using namespace ohprl;
  if (argc < 7) {
    std::cerr << "usage: vision_probe_frames PIPELINE MODE POLICY SEED STEPS OUT [KEY=VALUE]...\n";
    return 2;
  }
  std::vector<ConfigOverride> overrides = {{"run.policy", argv[3], "POLICY"},
                                           {"run.seed", argv[4], "SEED"},
                                           {"run.entities", "1", "vision_probe_frames"}};
  for (int i = 7; i < argc; ++i) {
    const std::string kv = argv[i];
    const auto eq = kv.find('=');
    if (eq == std::string::npos) {
      std::cerr << "vision_probe_frames: KEY=VALUE, not '" << kv << "'\n";
      return 2;
    }
    overrides.push_back({kv.substr(0, eq), kv.substr(eq + 1), kv});
  }
  try {
    const Pipeline pipeline = load_pipeline(argv[1], builtin_registry(), overrides, argv[2]);
    PipelineRun run(pipeline, nullptr);
    World& world = run.world();
    std::vector<double> outcome;  // success, episode: per step
    double episode = 0;
    run.run(std::strtoull(argv[5], nullptr, 10), [&](std::uint64_t) {
      const StepOutcome& step = world.components<StepOutcome>()[0];
      outcome.push_back(step.success ? 1 : 0);
      outcome.push_back(episode);
      if (step.done()) episode += 1;
      return true;
    });
    run.finish();
    const EncoderFrames& frames = world.resource<EncoderFrames>();
    const std::size_t width = world.resource<ObservationLayout>().size;
    std::ofstream images(std::string(argv[6]) + ".img", std::ios::binary);
    images.write(reinterpret_cast<const char*>(frames.images.data()),
                 static_cast<std::streamsize>(frames.images.size()));
    std::ofstream labels(std::string(argv[6]) + ".lab", std::ios::binary);
    for (std::size_t i = 0; i < frames.samples; ++i) {
      labels.write(reinterpret_cast<const char*>(frames.observations.data() + i * width),
                   static_cast<std::streamsize>(width * sizeof(double)));
      labels.write(reinterpret_cast<const char*>(outcome.data() + 2 * i), 2 * sizeof(double));
    }
    std::cerr << frames.samples << " steps, " << episode << " episodes ended; " << width + 2
              << " numbers a step in " << argv[6] << ".lab\n";
  } catch (const std::exception& e) {
    std::cerr << "vision_probe_frames: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
