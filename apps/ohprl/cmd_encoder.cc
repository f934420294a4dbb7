// ohprl encoder: train ohprl's own frozen image encoder on a task's camera images and simulator
// labels, write what its cameras see as pictures, or export one to ONNX
// (sessions/encoder_session.h).
#include "apps/ohprl/commands.h"
#include "sessions/encoder_session.h"

#include <cstdlib>

namespace ohprl::cli {
namespace {

// train's and frames' PIPELINE (nothing after it) and their required --out
sessions::PipelineChoice pipeline_argument(const Args& args, const std::string& action) {
  if (args.positional_count() > 2) {
    throw UsageError("encoder " + action + " PIPELINE: unexpected argument '" + args.positional(2) +
                     "'");
  }
  sessions::PipelineChoice choice = pipeline_choice(args, false);
  choice.file = args.positional(1);
  return choice;
}

std::string required_out(const Args& args, const char* what) {
  const auto out = args.value("out");
  if (!out) throw UsageError(std::string("--out ") + what + " is required");
  return *out;
}

// --focus LABEL:FROM:TO, the label as the report names it ("object1_in_object0[2]:6.0:6.6")
EncoderTrainingSettings::Focus parse_focus(const std::string& text) {
  const auto second = text.rfind(':');
  const auto first = second == std::string::npos ? second : text.rfind(':', second - 1);
  EncoderTrainingSettings::Focus focus;
  char* end = nullptr;
  if (first != std::string::npos && first > 0) {
    focus.label = text.substr(0, first);
    const std::string from = text.substr(first + 1, second - first - 1);
    const std::string to = text.substr(second + 1);
    focus.from = std::strtod(from.c_str(), &end);
    const bool from_ok = !from.empty() && *end == '\0';
    focus.to = std::strtod(to.c_str(), &end);
    if (from_ok && !to.empty() && *end == '\0' && focus.from <= focus.to) return focus;
  }
  throw UsageError("--focus LABEL:FROM:TO (FROM <= TO), not '" + text + "'");
}

int encoder(const Args& args) {
  const std::string& action = args.positional(0);
  if (action == "export") {
    if (args.positional_count() < 3) throw UsageError("encoder export ENCODER OUT.onnx");
    return sessions::export_encoder_onnx(args.positional(1), args.positional(2));
  }
  if (action == "frames") {
    sessions::CameraFramesRequest request;
    request.pipeline = pipeline_argument(args, action);
    request.out = required_out(args, "FOLDER");
    if (auto n = args.integer("steps", 0)) request.steps = *n;
    if (auto n = args.integer("every", 1)) request.every = *n;
    return sessions::write_camera_frames(request);
  }
  if (action != "train") {
    throw UsageError("encoder ACTION is train, frames or export, not '" + action + "'");
  }
  sessions::EncoderTrainRequest request;
  request.pipeline = pipeline_argument(args, action);
  request.out = required_out(args, "ENCODER.safetensors");
  EncoderTrainingSettings& s = request.settings;
  if (auto n = args.integer("steps", 1)) request.steps = *n;
  if (auto n = args.integer("epochs", 0)) s.epochs = static_cast<int>(*n);
  if (auto n = args.integer("batch", 2)) s.batch = static_cast<int>(*n);
  if (auto n = args.integer("shift", 0)) s.random_shift = static_cast<int>(*n);
  if (auto n = args.integer("map-grid", 0)) s.map_grid = static_cast<int>(*n);
  if (auto focus = args.value("focus")) s.focus = parse_focus(*focus);
  if (auto n = args.integer("train-seed", 0)) s.seed = static_cast<std::uint64_t>(*n);
  if (auto r = args.number("learning-rate", 1e-6, 1.0)) s.learning_rate = *r;
  if (auto h = args.number("holdout", 0.05, 0.5)) s.holdout = *h;
  return sessions::train_encoder_file(request);
}

}  // namespace

Command encoder_command() {
  CommandSpec spec;
  spec.name = "encoder";
  spec.summary = "train ohprl's own image encoder on simulator labels, picture its cameras, export";
  spec.positionals = {"ACTION", "FILE"};
  spec.optional_positionals = {"OUT"};
  spec.flags = {
      {"out", "ENCODER", "train: the encoder file to write (.safetensors); frames: the folder"},
      {"steps", "N",
       "train: ticks of frames to collect (default 6000); frames: ticks (default 200)"},
      {"every", "K", "frames: a picture of each camera every K ticks (default 10)"},
      {"epochs", "N", "train: passes over the frames (default 10)"},
      {"batch", "N", "train: frames per Adam step (default 32)"},
      {"learning-rate", "R", "train: Adam's step size (default 1e-3)"},
      {"shift", "PIXELS", "train: random shift of each image, HIL-SERL's crop (default 4)"},
      {"focus", "LABEL:FROM:TO",
       "train: half of every batch from frames with LABEL in [FROM, TO] (default: none)"},
      {"map-grid", "G",
       "train: the head also reads each map's means over G x G cells, as image_encoder's "
       "map_grid (default 0: keypoints only)"},
      {"holdout", "F", "train: share of the frames held out and only measured (default 0.15)"},
      {"train-seed", "S", "train: seed of the initialisation, batches and shifts (default 0)"},
      {"policy", "NAME", "train, frames: which of the pipeline's policies acts (run.policy)"},
      {"seed", "S", "train, frames: the pipeline's seed (run.seed)"},
      {"entities", "N", "train: environment instances (run.entities)"},
      {"mode", "NAME", "train, frames: the pipeline's mode (default encoder_frames)"},
      {"set", "KEY=VALUE", "train, frames: override a pipeline key", true}};
  spec.details =
      "  ohprl encoder train PIPELINE --out ENCODER.safetensors [flags]\n"
      "  ohprl encoder frames PIPELINE --out FOLDER [--steps N] [--every K]\n"
      "  ohprl encoder export ENCODER.safetensors OUT.onnx\n"
      "train runs the pipeline's encoder_frames mode for --steps ticks (its rgb_camera's images,\n"
      "and its observation: the objects' and the goal's features, the labels), trains the\n"
      "encoder with a linear head on the labels, prints the held-out R^2 of each label, and\n"
      "writes the encoder and ENCODER.report.yaml. frames writes what the rgb_camera gives\n"
      "entity 0 (after crop and resize) as FOLDER/tick-NNNNNN_CAMERA.png. export writes it\n"
      "as ONNX (OpenCV's dnn, onnxruntime and PyTorch read it) and prints the image_encoder\n"
      "settings for it.\n"
      "Example: ohprl encoder train pipelines/press_bell_vision.yaml --policy noisy_expert\n"
      "--out models/press_bell_encoder.safetensors";
  return {spec, encoder};
}

}  // namespace ohprl::cli
