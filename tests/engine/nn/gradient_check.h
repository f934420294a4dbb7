// Central finite differences in double precision against the hand-written backward passes.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/parallel_for.h"
#include "engine/core/random.h"
#include "engine/nn/parameters.h"

namespace ohprl::nn::testing {

/// Runs every index as its own job, last first: a result that depends on job order shows.
class ReversedParallelFor final : public ParallelFor {
 public:
  void run(std::size_t n, std::size_t /*grain*/,
           FunctionRef<void(std::size_t, std::size_t)> chunk) const override {
    for (std::size_t i = n; i-- > 0;) chunk(i, i + 1);
  }
};

inline constexpr double kStep = 1e-6;
inline constexpr double kTolerance = 1e-6;
// below this the two agree whatever their ratio: a central difference of a loss of order 1
// carries rounding noise of about 1e-16 / kStep = 1e-10 (the ASan build's code shows it on
// components of order 1e-5)
inline constexpr double kAbsoluteTolerance = 1e-9;

/// |analytic - numeric| relative to their size, with a floor so that two tiny numbers agree.
inline double relative_error(double analytic, double numeric) {
  return std::abs(analytic - numeric) / std::max(std::abs(analytic) + std::abs(numeric), 1e-7);
}

/// Checks d loss / d values[i] for every i against central differences. `loss` must recompute
/// everything from `values`.
template <class Values, class Analytic>
void expect_gradient(Values& values, const Analytic& analytic, const std::function<double()>& loss,
                     const std::string& what) {
  ASSERT_EQ(values.size(), analytic.size());
  double worst = 0;
  std::size_t worst_index = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double saved = values[i];
    values[i] = saved + kStep;
    const double up = loss();
    values[i] = saved - kStep;
    const double down = loss();
    values[i] = saved;
    const double numeric = (up - down) / (2 * kStep);
    const double error = std::abs(analytic[i] - numeric) < kAbsoluteTolerance
                             ? 0.0
                             : relative_error(analytic[i], numeric);
    if (error > worst) {
      worst = error;
      worst_index = i;
    }
    EXPECT_LT(error, kTolerance) << what << "[" << i << "]: analytic " << analytic[i]
                                 << ", numeric " << numeric;
  }
  ::testing::Test::RecordProperty(what + "_worst_relative_error", std::to_string(worst));
  (void)worst_index;
}

/// Random matrix with entries in [-scale, scale].
inline Matrix<double> random_matrix(RandomStream& rng, Eigen::Index rows, Eigen::Index cols,
                                    double scale = 1.0) {
  Matrix<double> m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = rng.uniform(-scale, scale);
  return m;
}

inline std::vector<double> flatten(const Matrix<double>& m) {
  return std::vector<double>(m.data(), m.data() + m.size());
}

}  // namespace ohprl::nn::testing
