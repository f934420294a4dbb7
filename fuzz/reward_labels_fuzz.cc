// The reward-label reader: any bytes are read or refused with a RuntimeError; what is read has
// one row of `width` values, one label and one episode per labelled step.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "engine/core/errors.h"
#include "fuzz/fuzz_input_file.h"
#include "systems/reward/reward_labels.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ohprl;
  try {
    const RewardLabels l = read_reward_labels(fuzz::write_input(data, size));
    if (l.rows.size() != l.count() * l.width || l.episodes.size() != l.count()) {
      std::fprintf(stderr, "reward labels read with inconsistent sizes\n");
      std::abort();
    }
    (void)l.positives();
  } catch (const RuntimeError&) {
  }
  return 0;
}
