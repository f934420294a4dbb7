// Demonstration files: successful expert transitions that prefill D_p, as safetensors (obs,
// action, reward, done, next_obs as float32 [N, size]) with metadata naming the format, its
// version, the observation layout and the action size. A file whose layout differs from the
// pipeline's is rejected, saying what differs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/arm.h"

namespace ohprl::learn {

inline constexpr const char* kDemonstrationFormat = "ohprl-demonstrations";
inline constexpr int kDemonstrationVersion = 1;

struct Demonstrations {
  std::size_t observation_size = 0;
  std::size_t action_size = 0;
  std::string observation_layout;                          // "name:size,name:size,..."
  std::vector<float> obs, action, reward, done, next_obs;  // row-major [count, size]
  [[nodiscard]] std::size_t count() const noexcept { return reward.size(); }

  void append(const double* o, const double* a, double r, bool d, const double* next);
  /// Every transition of `other` (of the same sizes) after this one's.
  void append_all(const Demonstrations& other);
  /// No transitions, the sizes and layout kept.
  void clear();
};

/// "tcp_position:3,gripper_width:1,..."
[[nodiscard]] std::string describe_layout(const ObservationLayout& layout);

void write_demonstrations(const std::string& path, const Demonstrations& demos);

/// Reads and checks a file: its format and version, its action size and (when not empty) its
/// observation layout against the pipeline's. Throws RuntimeError saying what differs.
[[nodiscard]] Demonstrations read_demonstrations(const std::string& path,
                                                 const std::string& expected_layout,
                                                 std::size_t expected_observation_size,
                                                 std::size_t expected_action_size);

}  // namespace ohprl::learn
