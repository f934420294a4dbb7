// The reward-model reader: any bytes are read or refused with a RuntimeError; a model that is
// read judges a row of its input size without fault.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/errors.h"
#include "fuzz/fuzz_input_file.h"
#include "systems/reward/reward_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ohprl;
  try {
    const RewardModel model = load_reward_model(fuzz::write_input(data, size));
    const std::vector<double> row(model.input_size(), 0.5);
    nn::MlpTape<float> tape;
    nn::Matrix<float> scratch;
    (void)model.probability(row.data(), tape, scratch);
  } catch (const RuntimeError&) {
  }
  return 0;
}
