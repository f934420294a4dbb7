// @system encoder_frame_recorder
// Keeps every entity's camera images and observation of every step, as the step left them: what
// `ohprl encoder train` learns from (sessions/encoder_session.h). It runs in the record phase,
// before the observe phase runs again for the entities a reset restarted, so the step that ends
// an episode (a press past the detector's travel) is kept as it was seen, not replaced by the
// next episode's first picture. Vision pipelines declare it in their encoder_frames modes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "components/arm.h"
#include "components/camera.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

/// The frames kept so far: sample after sample (a sample is one entity at one step), each its
/// cameras' pixels in CameraImages order and its observation's values.
struct EncoderFrames {
  OHPRL_RESOURCE(EncoderFrames);
  std::vector<std::uint8_t> images;
  std::vector<double> observations;
  std::size_t samples = 0;
};

class EncoderFrameRecorder final
    : public TypedSystem<Phase::record, const CameraImages, const Observation, EncoderFrames,
                         Created<EncoderFrames>> {
 public:
  struct Params {
    template <class V>
    void visit(V&) {}
  };
  explicit EncoderFrameRecorder(Params) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
