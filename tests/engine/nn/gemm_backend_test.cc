// The float products on every backend this build has: each matches a double-precision reference
// on every path gemm() takes, and every network's gradients (the ones layers_gradient_test checks
// against finite differences in double) come out of each backend within 1e-5 of OpenBLAS's, at
// the learner's own sizes. Also how a backend is chosen.
#include <gtest/gtest.h>
#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/random.h"
#include "engine/nn/critic.h"
#include "engine/nn/gate.h"
#include "engine/nn/gemm.h"
#include "engine/nn/gemm_backend.h"
#include "engine/nn/mlp.h"
#include "engine/nn/policy.h"

namespace ohprl::nn {
namespace {

/// Restores the process's backend when a test ends.
class BackendScope {
 public:
  BackendScope() : saved_(gemm_backend()) {}
  ~BackendScope() { set_gemm_backend(saved_); }
  BackendScope(const BackendScope&) = delete;
  BackendScope& operator=(const BackendScope&) = delete;

 private:
  GemmBackend saved_;
};

Matrix<float> random_float(RandomStream& rng, Eigen::Index rows, Eigen::Index cols) {
  Matrix<float> m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

/// The largest difference relative to the larger of the two vectors' largest entries: float
/// products summed in another order differ by rounding, relative to the sums' scale.
double relative_difference(const float* a, const float* b, std::size_t n) {
  double scale = 0, worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    scale = std::max({scale, double(std::abs(a[i])), double(std::abs(b[i]))});
    worst = std::max(worst, double(std::abs(a[i] - b[i])));
  }
  return scale == 0 ? worst : worst / scale;
}

double relative_difference(const Matrix<float>& a, const Matrix<float>& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  return relative_difference(a.data(), b.data(), std::size_t(a.size()));
}

double relative_difference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  return relative_difference(a.data(), b.data(), std::min(a.size(), b.size()));
}

class GemmOnBackend : public ::testing::TestWithParam<GemmBackend> {};

TEST_P(GemmOnBackend, FloatProductsMatchADoublePrecisionReferenceOnEveryPath) {
  BackendScope restore;
  set_gemm_backend(GetParam());
  RandomStream rng(21);
  // general, one column, one row, both, k = 1, odd sizes, and the learner's own shapes
  const Eigen::Index sizes[][3] = {{5, 4, 3},     {1, 4, 3},    {5, 1, 3},     {1, 1, 3},
                                   {5, 4, 1},     {17, 13, 29}, {256, 64, 39}, {256, 128, 256},
                                   {1, 256, 256}, {256, 1, 256}};
  for (const auto& mnk : sizes) {
    const Eigen::Index m = mnk[0], n = mnk[1], k = mnk[2];
    for (Op op_a : {Op::none, Op::transpose}) {
      for (Op op_b : {Op::none, Op::transpose}) {
        for (float beta : {0.0f, 1.5f}) {
          const Matrix<float> a =
              op_a == Op::none ? random_float(rng, m, k) : random_float(rng, k, m);
          const Matrix<float> b =
              op_b == Op::none ? random_float(rng, k, n) : random_float(rng, n, k);
          const Matrix<float> c0 = random_float(rng, m, n);
          Matrix<float> c = c0;
          gemm<float>(op_a, op_b, 0.5f, a, b, beta, c);
          const Eigen::MatrixXd ad = a.cast<double>(), bd = b.cast<double>();
          const Eigen::MatrixXd pa = op_a == Op::none ? ad : Eigen::MatrixXd(ad.transpose());
          const Eigen::MatrixXd pb = op_b == Op::none ? bd : Eigen::MatrixXd(bd.transpose());
          const Matrix<float> expected =
              (0.5 * pa * pb + double(beta) * c0.cast<double>()).cast<float>();
          EXPECT_LT(relative_difference(c, expected), 1e-6)
              << gemm_backend_name(GetParam()) << " m=" << m << " n=" << n << " k=" << k
              << " op_a=" << int(op_a) << " op_b=" << int(op_b) << " beta=" << beta;
        }
      }
    }
  }
}

TEST_P(GemmOnBackend, WorksOnStridedBlocksOfLargerMatrices) {
  BackendScope restore;
  set_gemm_backend(GetParam());
  RandomStream rng(22);
  const Matrix<float> big_a = random_float(rng, 40, 50), big_b = random_float(rng, 60, 30);
  Matrix<float> big_c = random_float(rng, 70, 80);
  const Matrix<float> untouched = big_c;
  // a 20x30 block of a times the transpose of a 10x30 block of b, into a 20x10 block of c
  gemm<float>(Op::none, Op::transpose, 1.0f, big_a.block(3, 5, 20, 30), big_b.block(7, 0, 10, 30),
              0.0f, big_c.block(11, 13, 20, 10));
  const Eigen::MatrixXd expected = big_a.block(3, 5, 20, 30).cast<double>() *
                                   big_b.block(7, 0, 10, 30).cast<double>().transpose();
  const Matrix<float> block = big_c.block(11, 13, 20, 10);
  EXPECT_LT(relative_difference(block, expected.cast<float>()), 1e-6);
  big_c.block(11, 13, 20, 10) = untouched.block(11, 13, 20, 10);
  EXPECT_EQ(big_c, untouched) << "nothing outside the block changed";
}

INSTANTIATE_TEST_SUITE_P(Backends, GemmOnBackend, ::testing::ValuesIn(available_gemm_backends()),
                         [](const ::testing::TestParamInfo<GemmBackend>& info) {
                           return std::string(gemm_backend_name(info.param));
                         });

/// Runs `compute` on OpenBLAS and on `backend` and returns the worst relative difference of
/// what it returns.
double backend_difference(GemmBackend backend, const std::function<std::vector<float>()>& compute) {
  BackendScope restore;
  set_gemm_backend(GemmBackend::openblas);
  const std::vector<float> reference = compute();
  set_gemm_backend(backend);
  return relative_difference(compute(), reference);
}

// Each network at the reference learner's sizes (observations 32, actions 7, 256x256 with
// LayerNorm, batches of 64): its outputs, its parameter gradients and its input gradients.
constexpr Eigen::Index kObs = 32, kAct = 7, kBatch = 64;
const std::vector<Eigen::Index> kHidden = {256, 256};
constexpr double kGradientTolerance = 1e-5;

std::vector<float> concatenated(std::initializer_list<const Matrix<float>*> matrices,
                                const Buffer<float>& grads) {
  std::vector<float> out(grads.begin(), grads.end());
  for (const Matrix<float>* m : matrices) out.insert(out.end(), m->data(), m->data() + m->size());
  return out;
}

class NetworksOnBackend : public ::testing::TestWithParam<GemmBackend> {};

TEST_P(NetworksOnBackend, MlpOutputsAndGradientsMatchOpenBlas) {
  RandomStream rng(31);
  Parameters<float> params;
  const Mlp<float> mlp(params, "m", MlpShape{kObs, kHidden, kAct, true, Activation::tanh});
  mlp.initialize(params, rng);
  const Matrix<float> x = random_float(rng, kObs, kBatch), w = random_float(rng, kAct, kBatch);
  const double difference = backend_difference(GetParam(), [&] {
    MlpTape<float> tape;
    mlp.forward(params, x, tape);
    params.zero_grad();
    Matrix<float> dx;
    mlp.backward(params, tape, w, &dx, &params.grads());
    return concatenated({&tape.output, &dx}, params.grads());
  });
  EXPECT_LT(difference, kGradientTolerance);
}

TEST_P(NetworksOnBackend, PolicySampleAndGradientsMatchOpenBlas) {
  RandomStream rng(32);
  Parameters<float> params;
  const TanhGaussianPolicy<float> policy(params, "pi", kObs, kAct, kHidden);
  policy.initialize(params, rng);
  const Matrix<float> obs = random_float(rng, kObs, kBatch);
  Matrix<float> noise(kAct, kBatch);
  for (Eigen::Index k = 0; k < noise.size(); ++k) noise.data()[k] = float(rng.normal());
  const Matrix<float> wa = random_float(rng, kAct, kBatch), wl = random_float(rng, 1, kBatch);
  const double difference = backend_difference(GetParam(), [&] {
    PolicySample<float> s;
    policy.sample(params, obs, noise, s);
    params.zero_grad();
    Matrix<float> d_obs;
    policy.backward(params, s, wa, wl, &d_obs, &params.grads());
    return concatenated({&s.action, &s.log_prob, &d_obs}, params.grads());
  });
  EXPECT_LT(difference, kGradientTolerance);
}

TEST_P(NetworksOnBackend, CriticEnsembleValuesAndGradientsMatchOpenBlas) {
  RandomStream rng(33);
  Parameters<float> params;
  const CriticEnsemble<float> critic(params, "q", kObs, kAct, 2, kHidden);
  critic.initialize(params, rng);
  const Matrix<float> obs = random_float(rng, kObs, kBatch),
                      action = random_float(rng, kAct, kBatch);
  const Matrix<float> w = random_float(rng, 2, kBatch);
  const double difference = backend_difference(GetParam(), [&] {
    CriticTapes<float> tapes;
    critic.forward(params, obs, action, tapes, nullptr);
    params.zero_grad();
    Matrix<float> d_action;
    critic.backward(params, tapes, w, &d_action, &params.grads(), nullptr);
    return concatenated({&tapes.q, &d_action}, params.grads());
  });
  EXPECT_LT(difference, kGradientTolerance);
}

TEST_P(NetworksOnBackend, GateAndGradientsMatchOpenBlas) {
  RandomStream rng(34);
  Parameters<float> params;
  const Gate<float> gate(params, "beta", kObs, kHidden);
  gate.initialize(params, rng);
  const Matrix<float> obs = random_float(rng, kObs, kBatch), w = random_float(rng, 1, kBatch);
  const double difference = backend_difference(GetParam(), [&] {
    GateTape<float> tape;
    gate.forward(params, obs, tape);
    params.zero_grad();
    gate.backward(params, tape, w, &params.grads());
    return concatenated({&tape.beta}, params.grads());
  });
  EXPECT_LT(difference, kGradientTolerance);
}

INSTANTIATE_TEST_SUITE_P(Backends, NetworksOnBackend,
                         ::testing::ValuesIn(available_gemm_backends()),
                         [](const ::testing::TestParamInfo<GemmBackend>& info) {
                           return std::string(gemm_backend_name(info.param));
                         });

std::atomic<int> signals_handled{0};
extern "C" void count_signal(int) {
  signals_handled.fetch_add(1);
}

// oneDNN's AVX-512 sgemm points the stack pointer into the heap; a signal handled on the thread
// during a product wrote its frame there and corrupted the heap (a crash at the next free, or
// later). A thread is sent a signal every 20 us while it runs the learner's products, with a
// handler installed, as Ctrl-C and SIGTERM have one during training.
TEST_P(GemmOnBackend, SignalsHandledDuringProductsLeaveTheHeapAndTheResultsIntact) {
  BackendScope restore;
  set_gemm_backend(GetParam());
  struct sigaction action {};
  action.sa_handler = count_signal;
  sigemptyset(&action.sa_mask);
  struct sigaction previous {};
  ASSERT_EQ(sigaction(SIGUSR1, &action, &previous), 0);
  signals_handled = 0;
  // the learner's shapes (m, n, k, op_a, op_b): forward, weight and input gradients, gemv
  const int shapes[][5] = {{256, 128, 256, 0, 0}, {256, 128, 39, 0, 0},  {1, 128, 256, 0, 0},
                           {256, 64, 256, 0, 0},  {256, 128, 256, 1, 0}, {256, 256, 128, 0, 1},
                           {14, 128, 256, 0, 0},  {256, 39, 128, 0, 1},  {39, 128, 256, 1, 0},
                           {256, 128, 1, 1, 0},   {14, 256, 64, 0, 1},   {256, 64, 14, 1, 0}};
  RandomStream rng(23);
  struct Product {
    Op op_a, op_b;
    Matrix<float> a, b, first, c;
  };
  std::vector<Product> products;
  for (const auto& s : shapes) {
    Product p{Op(s[3]), Op(s[4]), {}, {}, {}, {}};
    p.a = p.op_a == Op::none ? random_float(rng, s[0], s[2]) : random_float(rng, s[2], s[0]);
    p.b = p.op_b == Op::none ? random_float(rng, s[2], s[1]) : random_float(rng, s[1], s[2]);
    p.first.resize(s[0], s[1]);
    p.c.resize(s[0], s[1]);
    gemm<float>(p.op_a, p.op_b, 1.0f, p.a, p.b, 0.0f, p.first);
    products.push_back(std::move(p));
  }
  std::atomic<bool> done{false};
  const pthread_t computing = pthread_self();
  std::thread sender([&] {
    while (!done) {
      pthread_kill(computing, SIGUSR1);
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
  });
  int wrong = 0;
  for (int round = 0; round < 60; ++round) {
    for (Product& p : products) {
      gemm<float>(p.op_a, p.op_b, 1.0f, p.a, p.b, 0.0f, p.c);
      wrong += p.c == p.first ? 0 : 1;
      std::vector<char> churn(1000 + 37 * std::size_t(round));  // the heap in use meanwhile
      churn[0] = 1;
    }
  }
  done = true;
  sender.join();
  sigaction(SIGUSR1, &previous, nullptr);
  EXPECT_GT(signals_handled.load(), 100) << "the signals did not come";
  EXPECT_EQ(wrong, 0);
  // the heap: a burst of allocations of every size, each written and freed (glibc checks its
  // chunks' headers here and aborts on the corruption)
  for (std::size_t size = 16; size < (1u << 22); size *= 3) {
    std::vector<float> block(size, 1.0f);
    EXPECT_EQ(block.back(), 1.0f);
  }
}

TEST(GemmBackendChoice, NamesParseAndAnUnknownNameListsWhatTheBuildHas) {
  for (GemmBackend backend : available_gemm_backends()) {
    EXPECT_EQ(parse_gemm_backend(gemm_backend_name(backend), "test"), backend);
  }
  EXPECT_EQ(available_gemm_backends().back(), GemmBackend::openblas) << "OpenBLAS is always there";
  try {
    (void)parse_gemm_backend("mkl", "OHPRL_GEMM");
    FAIL() << "an unknown backend was accepted";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("OHPRL_GEMM"), std::string::npos) << message;
    EXPECT_NE(message.find("'mkl'"), std::string::npos) << message;
    EXPECT_NE(message.find("openblas"), std::string::npos) << message;
  }
}

TEST(GemmBackendChoice, TheChosenBackendRunsTheProducts) {
  // the same product differs in its last bits between two libraries that sum in other orders;
  // the same library gives the same bits every time
  BackendScope restore;
  RandomStream rng(35);
  const Matrix<float> a = random_float(rng, 256, 256), b = random_float(rng, 256, 128);
  std::vector<Matrix<float>> results;
  for (GemmBackend backend : available_gemm_backends()) {
    set_gemm_backend(backend);
    EXPECT_EQ(gemm_backend(), backend);
    Matrix<float> c(256, 128), again(256, 128);
    gemm<float>(Op::none, Op::none, 1.0f, a, b, 0.0f, c);
    gemm<float>(Op::none, Op::none, 1.0f, a, b, 0.0f, again);
    EXPECT_EQ(c, again) << gemm_backend_name(backend) << " is deterministic";
    results.push_back(c);
  }
  if (results.size() == 2) {
    EXPECT_NE(results[0], results[1]) << "two libraries ran";
  }
}

}  // namespace
}  // namespace ohprl::nn
