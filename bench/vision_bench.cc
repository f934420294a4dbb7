// What images cost the acting side (issue 19, goal: render, preprocess and encode three views in
// under 10 ms per step on one core): the rgb_camera system on press_bell with its scripted
// expert, the paper's three views (wrist, front, side), at several sizes, with and without
// shadows, Mesa's software GL on one thread, and at 64x64 (pipelines/press_bell_vision.yaml's
// size) through the shipped frozen encoder, natively and as its ONNX export in OpenCV's dnn, and
// the image reward classifier's four views (the three and `fingertips`) through its encoder.
// Medians over rounds interleaved in this one run.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/nn/conv_encoder.h"
#include "engine/nn/onnx_writer.h"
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
  std::string encoder;      // "", or the encoder file an image_encoder system loads
  bool fingertips = false;  // a fourth view, the image reward classifier's
};

constexpr const char* kEncoder = OHPRL_SOURCE_DIR "/models/press_bell_encoder.safetensors";
constexpr const char* kFingertipsEncoder =
    OHPRL_SOURCE_DIR "/models/press_bell_encoder_fingertips.safetensors";

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// press_bell's task pipeline with an rgb_camera system added
std::string write_pipeline(const std::filesystem::path& dir, const Setting& s) {
  const std::string path = (dir / ("cameras_" + std::to_string(s.size) +
                                   (s.shadows ? "_shadows" : "") + (s.fingertips ? "_four" : "") +
                                   std::filesystem::path(s.encoder).extension().string() + ".yaml"))
                               .string();
  std::ofstream out(path);
  out << "include: " << OHPRL_SOURCE_DIR << "/pipelines/tasks/press_bell.yaml\n"
      << "systems:\n  - name: cameras\n    type: rgb_camera\n"
      << "    params: {cameras: [wrist, front, side" << (s.fingertips ? ", fingertips" : "")
      << "], width: " << s.size << ", height: " << s.size
      << ", shadows: " << (s.shadows ? "true" : "false") << "}\n";
  if (!s.encoder.empty()) {
    out << "  - name: encoder\n    type: image_encoder\n    after: [cameras]\n"
        << "    params: {encoder: " << s.encoder;
    if (s.encoder.size() > 5 && s.encoder.substr(s.encoder.size() - 5) == ".onnx") {
      const nn::ConvEncoder own = nn::ConvEncoder::load(kEncoder);
      const auto& m = own.spec().mean;
      const auto& d = own.spec().deviation;
      out << ", mean: [" << m[0] << ", " << m[1] << ", " << m[2] << "], std: [" << d[0] << ", "
          << d[1] << ", " << d[2] << "]";
    }
    out << "}\n";
  }
  return path;
}

}  // namespace
}  // namespace ohprl

int main() {
  using namespace ohprl;
  ::setenv("LP_NUM_THREADS", "1", 1);  // one core, as the goal says
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ohprl-vision-bench";
  std::filesystem::create_directories(dir);
  const std::string onnx = (dir / "press_bell_encoder.onnx").string();
  nn::write_onnx(onnx, nn::encoder_onnx_graph(nn::ConvEncoder::load(kEncoder)));
  const std::vector<Setting> settings = {
      {64, false, ""},
      {64, false, kEncoder},
      {64, false, onnx},
      {96, false, ""},
      {128, false, ""},
      {128, true, ""},
      {64, false, kFingertipsEncoder, true}};  // pipelines/press_bell_vision_classifier.yaml
  std::vector<Pipeline> pipelines;
  for (const Setting& s : settings) {
    pipelines.push_back(load_pipeline(
        write_pipeline(dir, s), builtin_registry(),
        {{"run.executor", "serial", ""}, {"run.entities", "1", ""}, {"run.policy", "expert", ""}}));
  }
  std::vector<std::vector<double>> camera_ms(settings.size()), physics_ms(settings.size()),
      encoder_ms(settings.size());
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
        if (e.name == "encoder") encoder_ms[k].push_back(profiler.system(i).mean_ns() / 1e6);
      }
    }
  }
  std::printf(
      "Three camera views (wrist, front, side; four with fingertips where said) on press_bell, "
      "render + crop/resize/colour\nwith OpenCV, then the frozen encoder where named; one GL "
      "thread, one core, medians of %d rounds of %d steps\n\n%-34s %10s %10s %10s %12s\n",
      kRounds, kTicksPerRound, "setting", "render ms", "encode ms", "total ms", "x physics");
  for (std::size_t k = 0; k < settings.size(); ++k) {
    const double c = median(camera_ms[k]), ph = median(physics_ms[k]);
    const double e = encoder_ms[k].empty() ? 0.0 : median(encoder_ms[k]);
    const std::string encoder =
        settings[k].fingertips ? ", four views, own"
        : settings[k].encoder.empty()
            ? ""
            : (settings[k].encoder == kEncoder ? ", own encoder" : ", ONNX (OpenCV dnn)");
    std::printf("%3dx%-3d %-26s %10.2f %10.2f %10.2f %12.2f\n", settings[k].size, settings[k].size,
                ((settings[k].shadows ? "shadows" : "no shadows") + encoder).c_str(), c, e, c + e,
                (c + e) / ph);
  }
  const double chosen = median(camera_ms[1]) + median(encoder_ms[1]);
  std::printf(
      "\npipelines/press_bell_vision.yaml's setting (64x64, no shadows, own encoder): %.2f ms "
      "per step for render, preprocess and encode, against the 10 ms goal (%.2fx)\n",
      chosen, chosen / 10.0);
  const auto four_views =
      static_cast<std::size_t>(std::find_if(settings.begin(), settings.end(),
                                            [](const Setting& s) { return s.fingertips; }) -
                               settings.begin());
  const double four = median(camera_ms[four_views]) + median(encoder_ms[four_views]);
  std::printf(
      "pipelines/press_bell_vision_classifier.yaml's (the same and the fingertips view, for the "
      "image reward classifier): %.2f ms per step\n",
      four);
  std::filesystem::remove_all(dir);
  return 0;
}
