// The checkpoint loader: any bytes are loaded into a learner or refused with a RuntimeError; a
// refused file leaves the world as it was (checked by saving it again and comparing bytes every
// so often, since the comparison costs more than a load).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "engine/core/errors.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "fuzz/fuzz_input_file.h"
#include "fuzz/tiny_learner.h"
#include "systems/learn/checkpoint.h"
#include "systems/register_builtin.h"

namespace {

using namespace ohprl;

struct Learner {
  Pipeline pipeline =
      load_pipeline_text(fuzz::kTinyLearnerPipeline, "tiny-learner.yaml", builtin_registry());
  PipelineRun run{pipeline, nullptr};
};

std::string saved_bytes(const World& world) {
  const std::string path = fuzz::input_path() + ".saved";
  learn::save_checkpoint(path, world);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Learner* learner = new Learner;  // built once; never destroyed (no exit-time order)
  static std::uint64_t inputs = 0;
  World& world = learner->run.world();
  const bool compare = ++inputs % 64 == 0;
  const std::string before = compare ? saved_bytes(world) : std::string();
  try {
    learn::load_checkpoint(fuzz::write_input(data, size), world);
  } catch (const RuntimeError&) {
    if (compare && saved_bytes(world) != before) {
      std::fprintf(stderr, "a refused checkpoint changed the world\n");
      std::abort();
    }
  }
  return 0;
}
