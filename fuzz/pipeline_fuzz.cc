// The pipeline loader (YAML, includes, modes, methods, every system's parameters): any text is
// loaded or refused with a ConfigError or RuntimeError. A loaded pipeline's resolved form loads
// again to the same resolved form (what every run writes next to its outputs must be runnable).
// Includes resolve from pipelines/ of the source tree, so the shipped files can be included.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/core/errors.h"
#include "engine/pipeline/pipeline.h"
#include "systems/register_builtin.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ohprl;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = OHPRL_PIPELINES_DIR "/fuzz-input.yaml";
  std::string resolved;
  try {
    resolved = resolved_pipeline_yaml(load_pipeline_text(text, source, builtin_registry()));
  } catch (const ConfigError&) {
    return 0;
  } catch (const RuntimeError&) {
    return 0;
  }
  std::string again;
  try {
    again = resolved_pipeline_yaml(load_pipeline_text(resolved, source, builtin_registry()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "the resolved pipeline does not load: %s\n--- resolved:\n%s\n", e.what(),
                 resolved.c_str());
    std::abort();
  }
  if (again != resolved) {
    std::fprintf(stderr, "resolving twice differs\n--- once:\n%s\n--- twice:\n%s\n",
                 resolved.c_str(), again.c_str());
    std::abort();
  }
  return 0;
}
