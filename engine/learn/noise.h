// Standard-normal noise for reparameterised sampling, from a seeded stream.
#pragma once

#include "engine/core/random.h"
#include "engine/nn/parameters.h"

namespace ohprl::learn {

/// Fills `out` (resized to rows x cols: no allocation once it has that size) with N(0, 1) draws.
inline void fill_normal(RandomStream rng, Eigen::Index rows, Eigen::Index cols,
                        nn::Matrix<float>& out) {
  out.resize(rows, cols);
  for (Eigen::Index k = 0; k < out.size(); ++k) out.data()[k] = static_cast<float>(rng.normal());
}

}  // namespace ohprl::learn
