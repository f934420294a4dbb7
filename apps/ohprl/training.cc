#include "apps/ohprl/training.h"

namespace ohprl::cli {
namespace {

std::vector<ConfigOverride> without_training(const char* why) {
  std::vector<ConfigOverride> out;
  for (const std::string& name : kTrainingOnlySystems) {
    out.push_back({"systems." + name + ".enabled", "false", why});
  }
  out.push_back({"systems.arbiter.params.operator", "false", why});
  out.push_back({"systems.log.params.interventions", "false", why});
  return out;
}

}  // namespace

std::vector<ConfigOverride> evaluation_overrides() {
  std::vector<ConfigOverride> out = without_training("ohprl eval");
  out.push_back({"policies.learned.params.mode", "mean", "ohprl eval"});
  return out;
}

std::vector<ConfigOverride> demonstration_overrides() {
  std::vector<ConfigOverride> out = without_training("ohprl train (demonstrations)");
  out.push_back({"run.policy", "expert", "ohprl train (demonstrations)"});
  return out;
}

}  // namespace ohprl::cli
