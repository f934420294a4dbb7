#include "systems/vision/encoder_frame_recorder.h"

#include "engine/core/system_context.h"

namespace ohprl {

void EncoderFrameRecorder::prepare(SystemContext& context) const {
  context.emplace<EncoderFrames>();
}

void EncoderFrameRecorder::run(SystemContext& context, const View& data) const {
  const auto images = data.get<CameraImages>();
  const auto observations = data.get<Observation>();
  EncoderFrames& frames = data.get<EncoderFrames>();
  for (Entity e = 0; e < context.entities(); ++e) {
    for (const CameraImage& view : images[e].views) {
      frames.images.insert(frames.images.end(), view.pixels.begin(), view.pixels.end());
    }
    const std::vector<double>& values = observations[e].values;
    frames.observations.insert(frames.observations.end(), values.begin(), values.end());
    ++frames.samples;
  }
}

}  // namespace ohprl
