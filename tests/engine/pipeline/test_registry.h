// The registry pipeline tests load against: every built-in type, the synthetic ones, and a type
// with a required parameter.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/pipeline/system_registry.h"
#include "engine/testing/synthetic_systems.h"
#include "systems/register_builtin.h"

namespace ohprl::testing {

class NeedsTarget final : public System {
 public:
  struct Params {
    std::string target;
    double gain = 1.0;
    template <class V>
    void visit(V& v) {
      v("target", target, Spec("what to aim at").required());
      v("gain", gain, Spec("how hard").range(0, 10));
    }
  };
  explicit NeedsTarget(Params) {}
  void declare(Declaration& d) const override { d.write(synthetic_data_id("Synth11")); }
  void run(SystemContext&) const override {}
};

inline const SystemRegistry& test_registry() {
  static const SystemRegistry registry = [] {
    SystemRegistry r;
    register_builtin_systems(r);
    register_synthetic_systems(r);
    r.add<NeedsTarget>("needs_target", "has a required parameter");
    return r;
  }();
  return registry;
}

/// A fresh directory under the test temp dir.
inline std::string temp_dir(const std::string& name) {
  const char* base = std::getenv("TEST_TMPDIR");
  std::filesystem::path dir = std::filesystem::path(base ? base : "/tmp") /
                              ("ohprl-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace ohprl::testing
