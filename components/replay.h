// The two replay buffers of OHP-RL: D_online holds (s, a, r, d, s'), D_p holds intervention
// tuples (s, a_p, a_w, r, d, s'). Both are fixed-capacity rings of float32 columns, sized once.
#pragma once

#include <array>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/core/data_registry.h"
#include "engine/core/random.h"
#include "systems/learn/ohp_losses.h"

namespace ohprl {

class ReplayRing {
 public:
  ReplayRing(std::size_t capacity, std::size_t observation_size, std::size_t action_size,
             bool with_weak_action);

  /// Appends one transition, overwriting the oldest when full. `weak` may be null for D_online.
  void push(const double* obs, const double* action, const double* weak, double reward, bool done,
            const double* next_obs);

  /// Writes `count` transitions drawn uniformly (with replacement) into columns
  /// [column, column + count) of `out`, whose matrices must already have room.
  void sample_into(RandomStream& rng, std::size_t count, learn::Transitions<float>& out,
                   Eigen::Index column) const;

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t observation_size() const noexcept { return obs_size_; }
  [[nodiscard]] std::size_t action_size() const noexcept { return act_size_; }
  [[nodiscard]] bool has_weak_action() const noexcept { return with_weak_; }
  [[nodiscard]] std::uint64_t inserted() const noexcept { return inserted_; }

  // storage, for checkpoints: column-major, one column per slot
  std::vector<float> obs, action, weak, reward, done, next_obs;
  /// Restores the ring's position after its storage was loaded.
  void restore(std::size_t size, std::size_t next, std::uint64_t inserted);
  [[nodiscard]] std::size_t next_slot() const noexcept { return next_; }

 private:
  std::size_t capacity_, obs_size_, act_size_;
  bool with_weak_;
  std::size_t size_ = 0, next_ = 0;
  std::uint64_t inserted_ = 0;
};

/// A step waiting for its next observation before it becomes a transition.
struct PendingTransition {
  OHPRL_COMPONENT(PendingTransition);
  bool staged = false;
  std::vector<double> obs;
  std::array<double, 7> action{};  // normalised (a_p on a takeover)
  std::array<double, 7> weak{};    // normalised a_w, takeover steps only
  bool takeover = false;
  double reward = 0.0;
  bool done = false;
};

struct OnlineBuffer {
  OHPRL_RESOURCE(OnlineBuffer);
  OnlineBuffer(std::size_t capacity, std::size_t obs, std::size_t act)
      : ring(capacity, obs, act, false) {}
  ReplayRing ring;
};

struct PreferenceBuffer {
  OHPRL_RESOURCE(PreferenceBuffer);
  PreferenceBuffer(std::size_t capacity, std::size_t obs, std::size_t act)
      : ring(capacity, obs, act, true) {}
  ReplayRing ring;
};

/// One learner iteration's mini-batches. batches[k] is B_base for critic update k: the online
/// part in its first `online` columns, then the preference part (with its weak actions, which
/// the base update ignores). The actor and the gates use the last batch.
struct LearnerBatch {
  OHPRL_RESOURCE(LearnerBatch);
  std::vector<learn::Transitions<float>> batches;
  Eigen::Index online = 0;      // columns from D_online
  Eigen::Index preference = 0;  // columns from D_p

  /// The online or preference columns of the last batch.
  [[nodiscard]] learn::Transitions<float> online_part() const { return part(0, online); }
  [[nodiscard]] learn::Transitions<float> preference_part() const {
    return part(online, preference);
  }

 private:
  [[nodiscard]] learn::Transitions<float> part(Eigen::Index first, Eigen::Index count) const {
    const learn::Transitions<float>& b = batches.back();
    return {b.obs.middleCols(first, count),       b.action.middleCols(first, count),
            b.reward.middleCols(first, count),    b.done.middleCols(first, count),
            b.next_obs.middleCols(first, count), b.weak_action.middleCols(first, count)};
  }
};

}  // namespace ohprl
