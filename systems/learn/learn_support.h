// Small things the learner systems share.
#pragma once

#include "engine/core/random.h"
#include "engine/nn/parameters.h"

namespace ohprl::learn {

/// Standard-normal noise for reparameterised sampling, from a seeded stream.
inline nn::Matrix<float> normal_noise(RandomStream rng, Eigen::Index rows, Eigen::Index cols) {
  nn::Matrix<float> out(rows, cols);
  for (Eigen::Index k = 0; k < out.size(); ++k) out.data()[k] = static_cast<float>(rng.normal());
  return out;
}

}  // namespace ohprl::learn
