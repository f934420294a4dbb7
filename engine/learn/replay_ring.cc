#include "engine/learn/replay_ring.h"

#include <algorithm>
#include <stdexcept>

namespace ohprl {

ReplayRing::ReplayRing(std::size_t capacity, std::size_t observation_size, std::size_t action_size,
                       bool with_weak_action)
    : obs(capacity * observation_size),
      action(capacity * action_size),
      weak(with_weak_action ? capacity * action_size : 0),
      reward(capacity),
      done(capacity),
      next_obs(capacity * observation_size),
      segment_start(capacity),
      demo(capacity),
      kind(capacity),
      capacity_(capacity),
      obs_size_(observation_size),
      act_size_(action_size),
      with_weak_(with_weak_action) {
  if (capacity == 0) throw std::invalid_argument("a replay buffer needs a capacity of at least 1");
}

void ReplayRing::push(const double* o, const double* a, const double* w, double r, bool d,
                      const double* next, RowFlags flags) {
  const std::size_t slot = next_;
  std::copy(o, o + obs_size_, obs.begin() + static_cast<std::ptrdiff_t>(slot * obs_size_));
  std::copy(next, next + obs_size_,
            next_obs.begin() + static_cast<std::ptrdiff_t>(slot * obs_size_));
  std::copy(a, a + act_size_, action.begin() + static_cast<std::ptrdiff_t>(slot * act_size_));
  if (with_weak_) {
    if (w == nullptr) throw std::logic_error("a preference tuple needs its weak action");
    std::copy(w, w + act_size_, weak.begin() + static_cast<std::ptrdiff_t>(slot * act_size_));
  }
  reward[slot] = static_cast<float>(r);
  done[slot] = d ? 1.0f : 0.0f;
  segment_start[slot] = flags.segment_start ? 1.0f : 0.0f;
  demo[slot] = flags.demo ? 1.0f : 0.0f;
  kind[slot] = static_cast<float>(flags.kind);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++inserted_;
}

void ReplayRing::sample_into(RandomStream& rng, std::size_t count, learn::Transitions<float>& out,
                             Eigen::Index column) const {
  if (size_ == 0) throw std::logic_error("sampling from an empty replay buffer");
  const auto o = static_cast<Eigen::Index>(obs_size_), a = static_cast<Eigen::Index>(act_size_);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t slot = rng.below(size_);
    const Eigen::Index c = column + static_cast<Eigen::Index>(k);
    out.obs.col(c) = Eigen::Map<const Eigen::VectorXf>(obs.data() + slot * obs_size_, o);
    out.next_obs.col(c) = Eigen::Map<const Eigen::VectorXf>(next_obs.data() + slot * obs_size_, o);
    out.action.col(c) = Eigen::Map<const Eigen::VectorXf>(action.data() + slot * act_size_, a);
    if (with_weak_) {
      out.weak_action.col(c) = Eigen::Map<const Eigen::VectorXf>(weak.data() + slot * act_size_, a);
    }
    out.reward(0, c) = reward[slot];
    out.done(0, c) = done[slot];
    out.segment_start(0, c) = segment_start[slot];
    out.demo(0, c) = demo[slot];
    if (out.kind.cols() > 0) out.kind(0, c) = kind[slot];
  }
}

void ReplayRing::restore(std::size_t size, std::size_t next, std::uint64_t inserted) {
  if (size > capacity_ || next >= capacity_)
    throw std::invalid_argument("ring position out of range");
  size_ = size;
  next_ = next;
  inserted_ = inserted;
}

}  // namespace ohprl
