// The demonstration reader: any bytes are read or refused with a RuntimeError; what is read has
// consistent sizes (every column count() rows of its width).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "engine/core/errors.h"
#include "fuzz/fuzz_input_file.h"
#include "fuzz/tiny_learner.h"
#include "systems/learn/demonstrations.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ohprl;
  try {
    const learn::Demonstrations d = learn::read_demonstrations(
        fuzz::write_input(data, size), "", fuzz::kTinyObservationSize, fuzz::kTinyActionSize);
    const std::size_t n = d.count();
    if (d.obs.size() != n * d.observation_size || d.next_obs.size() != n * d.observation_size ||
        d.action.size() != n * d.action_size || d.done.size() != n) {
      std::fprintf(stderr, "demonstrations read with inconsistent sizes\n");
      std::abort();
    }
  } catch (const RuntimeError&) {
  }
  return 0;
}
