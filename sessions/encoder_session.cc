#include "sessions/encoder_session.h"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "components/arm.h"
#include "components/camera.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/nn/onnx_writer.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "systems/sensors/observation_features.h"
#include "systems/vision/encoder_frame_recorder.h"

namespace ohprl::sessions {

namespace {

// the folder a file goes in, made if missing (runs/, models/ on a fresh checkout)
void make_parent(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

// the observation's entries that only the simulator knows: what the encoder learns to see
std::vector<ObservationLayout::Feature> label_features(const ObservationLayout& layout,
                                                       const std::string& file) {
  std::vector<ObservationLayout::Feature> labels;
  for (const ObservationLayout::Feature& f : layout.features) {
    const auto& all = observation_features();
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](const ObservationFeature& o) { return o.name == f.name; });
    if (it != all.end() && (it->needs & kPrivilegedNeeds) != 0) labels.push_back(f);
  }
  if (labels.empty()) {
    throw UsageError(file +
                     ": the frames' observation holds no object or goal features, so there is "
                     "nothing to label the images with (its encoder_frames mode observes them)");
  }
  return labels;
}

std::string report_yaml(const EncoderTrainRequest& request, const EncoderReport& report,
                        const nn::ConvEncoder& encoder, std::int64_t samples, double seconds) {
  std::ostringstream out;
  out << "# How " << request.out << " was trained (ohprl encoder train), and what it measured\n";
  out << "encoder: " << encoder.id() << "\n";
  out << "architecture: \"" << encoder.spec().architecture() << "\"\n";
  out << "pipeline: " << request.pipeline.file << "\n";
  out << "mode: " << (request.pipeline.mode.empty() ? "encoder_frames" : request.pipeline.mode)
      << "\n";
  for (const ConfigOverride& o : request.pipeline.overrides) {
    out << "# " << o.path << " = " << o.value << "\n";
  }
  out << "steps: " << request.steps << "\n";
  out << "samples: " << samples << "\n";
  out << "training_samples: " << report.training_samples << "\n";
  out << "holdout_samples: " << report.holdout_samples << "\n";
  out << "epochs: " << request.settings.epochs << "\n";
  out << "batch: " << request.settings.batch << "\n";
  out << "learning_rate: " << request.settings.learning_rate << "\n";
  out << "random_shift: " << request.settings.random_shift << "\n";
  out << "map_grid: " << request.settings.map_grid << "\n";
  if (!request.settings.focus.label.empty()) {
    out << "focus: {label: \"" << request.settings.focus.label
        << "\", from: " << request.settings.focus.from << ", to: " << request.settings.focus.to
        << "}\n";
  }
  out << "seed: " << request.settings.seed << "\n";
  out << "seconds: " << std::fixed << std::setprecision(1) << seconds << "\n";
  out << std::setprecision(4);
  out << "epoch_loss: [";
  for (std::size_t i = 0; i < report.epoch_loss.size(); ++i) {
    out << (i ? ", " : "") << report.epoch_loss[i];
  }
  out << "]\n";
  out << "holdout_mean_r2: " << report.mean_r2() << "\n";
  out << "holdout:\n";
  for (const EncoderReport::Label& l : report.labels) {
    out << "  - {label: \"" << l.name << "\", r2: " << l.r2 << ", rmse: " << l.rmse
        << (l.constant ? ", constant: true" : "") << "}\n";
  }
  return out.str();
}

}  // namespace

EncoderDataset collect_encoder_frames(const PipelineChoice& given, std::int64_t steps) {
  PipelineChoice choice = given;
  if (choice.mode.empty()) choice.mode = "encoder_frames";
  const Pipeline pipeline = load(choice);
  PipelineRun run(pipeline, nullptr);
  World& world = run.world();
  if (!world.has<CameraLayout>() || !world.has<ObservationLayout>()) {
    throw UsageError(choice.file + " (mode " + choice.mode +
                     "): encoder frames need an rgb_camera system and an observation");
  }
  const CameraLayout& cameras = world.resource<CameraLayout>();
  if (cameras.order != "rgb") throw UsageError(choice.file + ": the rgb_camera must give RGB");
  const std::vector<ObservationLayout::Feature> labels =
      label_features(world.resource<ObservationLayout>(), choice.file);
  EncoderDataset data;
  // one encoder takes one image size: a camera of another size gets an encoder of its own
  const CameraLayout::View& first = cameras.views.front();
  for (const CameraLayout::View& v : cameras.views) {
    if (v.width != first.width || v.height != first.height) {
      throw UsageError(choice.file + " (mode " + choice.mode +
                       "): an encoder trains on images of one size; camera " + first.camera +
                       " is " + std::to_string(first.width) + "x" + std::to_string(first.height) +
                       ", " + v.camera + " " + std::to_string(v.width) + "x" +
                       std::to_string(v.height));
    }
  }
  data.width = first.width;
  data.height = first.height;
  data.cameras = static_cast<int>(cameras.views.size());
  for (const ObservationLayout::Feature& f : labels) {
    for (std::size_t k = 0; k < f.size; ++k) {
      data.label_names.push_back(f.name + "[" + std::to_string(k) + "]");
    }
  }
  if (!world.has<EncoderFrames>()) {
    throw UsageError(choice.file + " (mode " + choice.mode +
                     "): encoder frames need an encoder_frame_recorder system (its "
                     "encoder_frames mode declares one)");
  }
  run.run(static_cast<std::uint64_t>(steps), [&](std::uint64_t done) {
    if (done % 1000 == 0) std::cerr << "\rencoder frames: " << done << "/" << steps << std::flush;
    return true;
  });
  run.finish();
  std::cerr << "\n";
  EncoderFrames& frames = world.resource<EncoderFrames>();
  const std::size_t width = world.resource<ObservationLayout>().size;
  const std::size_t picture = static_cast<std::size_t>(data.width) * data.height * 3 * data.cameras;
  if (frames.observations.size() != frames.samples * width ||
      frames.images.size() != frames.samples * picture) {
    throw RuntimeError(choice.file + " (mode " + choice.mode + "): the encoder frames hold " +
                       std::to_string(frames.images.size()) + " bytes of pictures and " +
                       std::to_string(frames.observations.size()) + " observation values for " +
                       std::to_string(frames.samples) + " samples");
  }
  data.images = std::move(frames.images);
  for (std::size_t i = 0; i < frames.samples; ++i) {
    const double* observation = frames.observations.data() + i * width;
    for (const ObservationLayout::Feature& f : labels) {
      data.labels.insert(data.labels.end(), observation + f.offset,
                         observation + f.offset + f.size);
    }
  }
  return data;
}

int train_encoder_file(const EncoderTrainRequest& request) {
  install_stop_handlers();
  if (std::filesystem::path(request.out).extension() != ".safetensors") {
    throw UsageError("--out: an encoder file ends in .safetensors, not '" + request.out + "'");
  }
  const auto start = std::chrono::steady_clock::now();
  const EncoderDataset data = collect_encoder_frames(request.pipeline, request.steps);
  if (stop_requested()) return kExitInterrupted;
  EncoderTrainingSettings settings = request.settings;
  if (settings.name.empty() || settings.name == "encoder") {
    settings.name = std::filesystem::path(request.out).stem().string();
  }
  std::cout << data.samples() << " frames of " << data.cameras << " cameras at " << data.width
            << "x" << data.height << ", " << data.label_names.size() << " labels\n";
  EncoderReport report;
  const nn::ConvEncoder encoder =
      train_encoder(data, settings, report, [&](int epoch, double loss) {
        std::cout << "epoch " << epoch << "/" << settings.epochs << "  loss " << loss << std::endl;
      });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "held out (" << report.holdout_samples << " frames): mean R^2 " << report.mean_r2()
            << "\n";
  for (const EncoderReport::Label& l : report.labels) {
    std::cout << "  " << l.name << "  R^2 " << l.r2 << "  rmse " << l.rmse
              << (l.constant ? "  (constant in the frames: not learned)" : "") << "\n";
  }
  make_parent(request.out);
  encoder.save(request.out);
  const std::string report_path =
      (std::filesystem::path(request.out).replace_extension(".report.yaml")).string();
  write_file_atomically(
      report_path,
      report_yaml(request, report, encoder, static_cast<std::int64_t>(data.samples()), seconds));
  std::cout << "encoder " << encoder.id() << " in " << request.out << " (report " << report_path
            << ")\n";
  return kExitOk;
}

int write_camera_frames(const CameraFramesRequest& request) {
  install_stop_handlers();
  PipelineChoice choice = request.pipeline;
  if (choice.mode.empty()) choice.mode = "encoder_frames";
  const Pipeline pipeline = load(choice);
  PipelineRun run(pipeline, nullptr);
  World& world = run.world();
  if (!world.has<CameraLayout>()) {
    throw UsageError(choice.file + " (mode " + choice.mode + "): it has no rgb_camera system");
  }
  if (world.entities() == 0) throw UsageError("encoder frames pictures entity 0: the run has none");
  const bool rgb = world.resource<CameraLayout>().order == "rgb";
  std::filesystem::create_directories(request.out);
  std::int64_t written = 0;
  const auto write = [&](std::uint64_t tick) {
    for (const CameraImage& view : world.components<CameraImages>()[0].views) {
      // OpenCV writes BGR; the pixels are only wrapped, then converted into `bgr`
      const cv::Mat pixels(view.height, view.width, CV_8UC3,
                           const_cast<std::uint8_t*>(view.pixels.data()));
      cv::Mat bgr;
      if (rgb) {
        cv::cvtColor(pixels, bgr, cv::COLOR_RGB2BGR);
      } else {
        bgr = pixels;
      }
      std::ostringstream name;
      name << "tick-" << std::setw(6) << std::setfill('0') << tick << "_" << view.camera << ".png";
      const std::string path = (std::filesystem::path(request.out) / name.str()).string();
      if (!cv::imwrite(path, bgr)) throw std::runtime_error("cannot write '" + path + "'");
      ++written;
    }
  };
  write(0);
  run.run(static_cast<std::uint64_t>(request.steps), [&](std::uint64_t done) {
    if (static_cast<std::int64_t>(done) % request.every == 0) write(done);
    return true;
  });
  run.finish();
  std::cout << written << " pictures in " << request.out << "\n";
  return stop_requested() ? kExitInterrupted : kExitOk;
}

int export_encoder_onnx(const std::string& encoder_file, const std::string& onnx_file) {
  const nn::ConvEncoder encoder = nn::ConvEncoder::load(encoder_file);
  make_parent(onnx_file);
  nn::write_onnx(onnx_file, nn::encoder_onnx_graph(encoder));
  const auto& s = encoder.spec();
  std::cout << encoder.id() << " as ONNX in " << onnx_file << ": input images [N, 3, " << s.height
            << ", " << s.width << "], output features [N, " << encoder.outputs()
            << "]\nan image_encoder on it: {encoder: " << onnx_file << ", mean: [" << s.mean[0]
            << ", " << s.mean[1] << ", " << s.mean[2] << "], std: [" << s.deviation[0] << ", "
            << s.deviation[1] << ", " << s.deviation[2] << "]}\n";
  return kExitOk;
}

}  // namespace ohprl::sessions
