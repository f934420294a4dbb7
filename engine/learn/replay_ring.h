// A fixed-capacity ring of transitions in float32 columns, sized once: D_online holds
// (s, a, r, d, s'), D_p also the rejected action a_w of each (s, a_p, a_w, r, d, s').
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/random.h"
#include "engine/learn/transitions.h"

namespace ohprl {

/// What a row is, beyond its transition: the baselines tell intervention onsets and
/// demonstrations apart (HACO's cost and PVP*'s labels use onsets only).
struct RowFlags {
  bool segment_start = false;  // the first step of a takeover segment
  bool demo = false;           // recorded from a demonstration, not online
  std::uint8_t kind = 0;       // a takeover's kind of correction (TakeoverKind; 0: clean)
};

class ReplayRing {
 public:
  ReplayRing(std::size_t capacity, std::size_t observation_size, std::size_t action_size,
             bool with_weak_action);

  /// Appends one transition, overwriting the oldest when full. `weak` may be null for D_online.
  void push(const double* obs, const double* action, const double* weak, double reward, bool done,
            const double* next_obs, RowFlags flags = {});

  /// Writes `count` transitions drawn uniformly (with replacement) into columns
  /// [column, column + count) of `out`, whose matrices must already have room (segment_start,
  /// demo and kind included; a batch without a kind row is left without one).
  void sample_into(RandomStream& rng, std::size_t count, learn::Transitions<float>& out,
                   Eigen::Index column) const;

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t observation_size() const noexcept { return obs_size_; }
  [[nodiscard]] std::size_t action_size() const noexcept { return act_size_; }
  [[nodiscard]] bool has_weak_action() const noexcept { return with_weak_; }
  [[nodiscard]] std::uint64_t inserted() const noexcept { return inserted_; }

  // storage, for checkpoints: column-major, one column per slot
  std::vector<float> obs, action, weak, reward, done, next_obs, segment_start, demo, kind;
  /// Restores the ring's position after its storage was loaded.
  void restore(std::size_t size, std::size_t next, std::uint64_t inserted);
  [[nodiscard]] std::size_t next_slot() const noexcept { return next_; }

 private:
  std::size_t capacity_, obs_size_, act_size_;
  bool with_weak_;
  std::size_t size_ = 0, next_ = 0;
  std::uint64_t inserted_ = 0;
};

}  // namespace ohprl
