// Learner speed at the reference size: one full OHP-RL iteration of the shipped learner pipeline
// (pipelines/learn/ohp_learner.yaml: 2 critic updates on batches of 256 = 128 online + 128
// preference, the actor and temperature, both gates, the gate-guided step) with observations of
// 32, actions of 7, MLPs of 256x256 with LayerNorm, 2 critics and a 256x256 gate.
//
// Everything below is measured in this one run, in interleaved rounds so that the machine's noise
// falls on every configuration alike (medians over rounds):
//   - ms per step on the serial executor and on tbb with 1 and 2 workers;
//   - the step's GEMM FLOPs (every product the networks ran, recorded through nn::gemm), the
//     achieved GFLOP/s, the same GEMMs replayed alone on every backend the build has (OpenBLAS,
//     oneDNN), and the ratio of the step to its GEMMs alone on the backend it ran on (OHPRL_GEMM);
//   - the same GEMMs replayed on both cores at once (a copy on a second thread): what each
//     core's products cost while the other core runs its own, against alone;
//   - the speedup of 2 workers over 1;
//   - batch-1 policy inference (the mean action, tape reused);
//   - the products grouped by shape, each group replayed alone (where the product time goes);
//   - with python3-torch installed, the same step written plainly in PyTorch
//     (bench/torch_learner_step.py, one thread), and the ratio.
// Arguments path=value override the learner pipeline (systems.learner.params.batch_blocks=4);
// --profile=W runs only the tbb learner on W workers for 500 steps, for a profiler
// (perf record -g ./build/release/bench/learner_bench --profile=2).
// Goals (issue 18): 2 workers at 6 ms or less per step and at least 9x the PyTorch step; one
// worker at least 4x PyTorch; each within 1.3x of its GEMMs alone (2 workers: of half of them);
// batch-1 inference under 15 us. Issue 37, where the CPU has AVX-512 BF16: the same learner with
// bf16 products (learner_setup precision) in the same rounds, 1 worker at 4.5 ms or less and 2
// at 3.3 ms or less, and 2 workers at least 6x the better of PyTorch fp32 and bf16 autocast.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/deferred_signals.h"
#include "engine/nn/gemm.h"
#include "engine/nn/gemm_backend.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "engine/schedule/profiler.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

constexpr int kObservation = 32, kAction = 7;
constexpr int kRounds = 15, kStepsPerRound = 8;

std::vector<ConfigOverride> user_overrides;  // path=value arguments, applied to every run

Pipeline reference_learner(const std::string& executor, int workers, const std::string& precision) {
  const std::string obs = std::to_string(kObservation);
  std::vector<ConfigOverride> overrides = {
      {"systems.learner.params.precision", precision, ""},
      {"run.executor", executor, ""},
      {"run.workers", std::to_string(workers), ""},
      {"systems.learner.params.observation_size", obs, ""},
      {"systems.learner.params.action_size", std::to_string(kAction), ""},
      {"systems.buffers.params.observation_size", obs, ""},
      {"systems.buffers.params.online_capacity", "5000", ""},
      {"systems.buffers.params.preference_capacity", "5000", ""}};
  overrides.insert(overrides.end(), user_overrides.begin(), user_overrides.end());
  return load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/learn/ohp_learner.yaml",
                       builtin_registry(), overrides);
}

void fill_buffers(World& world) {
  RandomStream rng(1);
  for (int i = 0; i < 5000; ++i) {
    double s[kObservation], n[kObservation], a[kAction], w[kAction];
    for (double& x : s) x = rng.uniform(-1, 1);
    for (double& x : n) x = rng.uniform(-1, 1);
    for (double& x : a) x = rng.uniform(-1, 1);
    for (double& x : w) x = rng.uniform(-1, 1);
    world.resource<OnlineBuffer>().ring.push(s, a, nullptr, rng.uniform(), false, n);
    world.resource<PreferenceBuffer>().ring.push(s, a, w, rng.uniform(), false, n);
  }
}

struct Learner {
  std::string label;
  Pipeline pipeline;
  Profiler profiler;
  std::unique_ptr<PipelineRun> run;
  Learner(std::string l, const std::string& executor, int workers,
          const std::string& precision = "fp32")
      : label(std::move(l)),
        pipeline(reference_learner(executor, workers, precision)),
        profiler(pipeline.schedule->size(), workers) {
    run = std::make_unique<PipelineRun>(pipeline, &profiler);
    fill_buffers(run->world());
    run->run(2);  // warm: tapes and workspaces take their sizes
  }
};

double seconds(const std::function<void()>& body) {
  const auto t0 = std::chrono::steady_clock::now();
  body();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The same step in plain PyTorch, one thread (with `autocast`, its products in bf16 under
// torch.autocast); a negative value when it could not run.
double torch_step_ms(bool autocast = false) {
  // Debian's python3-torch lives under /usr/bin/python3, which a pyenv python3 on PATH may hide
  const char* python = std::getenv("OHPRL_PYTHON");
  const std::string command = "OMP_NUM_THREADS=1 " +
                              std::string(python != nullptr ? python : "/usr/bin/python3") + " " +
                              std::string(OHPRL_SOURCE_DIR) + "/bench/torch_learner_step.py" +
                              (autocast ? " --bf16" : "") + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  char line[512];
  double ms = -1;
  std::string output;
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    output += line;
    std::sscanf(line, "torch_ms_per_step=%lf", &ms);
  }
  if (::pclose(pipe) != 0 || ms <= 0) {
    std::printf("PyTorch comparison skipped: %s", output.empty() ? "no output\n" : output.c_str());
    std::printf("(it needs Debian's python3-torch: apt-get install python3-torch)\n");
    return -1;
  }
  return ms;
}

// The step's products grouped by shape, each group replayed alone on the active backend: which
// shapes the product time goes to (the small and the thin ones run far below the large ones)
void print_shapes(const std::vector<nn::GemmShape>& shapes) {
  struct Group {
    nn::GemmShape shape;
    std::vector<nn::GemmShape> members;
  };
  std::vector<Group> groups;
  for (const nn::GemmShape& s : shapes) {
    const auto same = [&](const Group& g) {
      return g.shape.op_a == s.op_a && g.shape.op_b == s.op_b && g.shape.m == s.m &&
             g.shape.n == s.n && g.shape.k == s.k && g.shape.single_precision == s.single_precision;
    };
    auto it = std::find_if(groups.begin(), groups.end(), same);
    if (it == groups.end()) it = groups.insert(groups.end(), Group{s, {}});
    it->members.push_back(s);
  }
  struct Row {
    std::string label;
    std::size_t count;
    double seconds, flops;
  };
  std::vector<Row> rows;
  double total = 0;
  const DeferredSignals deferred;  // as in the learner's update systems and the other replays
  for (const Group& g : groups) {
    nn::GemmReplay replay(g.members);
    replay.run();
    std::vector<double> t;
    for (int r = 0; r < 7; ++r) t.push_back(seconds([&] { replay.run(); }));
    const auto op = [](nn::Op o) { return o == nn::Op::none ? "N" : "T"; };
    const std::string label = std::string(g.shape.single_precision ? "f " : "d ") +
                              op(g.shape.op_a) + op(g.shape.op_b) + " " +
                              std::to_string(g.shape.m) + "x" + std::to_string(g.shape.n) + "x" +
                              std::to_string(g.shape.k);
    rows.push_back({label, g.members.size(), median(t), replay.flops()});
    total += rows.back().seconds;
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& a, const Row& b) { return a.seconds > b.seconds; });
  std::printf("\nthe products by shape (f/d, op, m x n x k), each group replayed alone\n");
  std::printf("%-22s %6s %10s %10s %8s\n", "shape", "count", "ms/step", "GFLOP/s", "share");
  for (const Row& r : rows) {
    std::printf("%-22s %6zu %10.3f %10.1f %7.1f%%\n", r.label.c_str(), r.count, 1e3 * r.seconds,
                r.flops / r.seconds / 1e9, 100 * r.seconds / total);
  }
}

const char* verdict(bool met) {
  return met ? "goal met" : "goal MISSED";
}

}  // namespace
}  // namespace ohprl

int main(int argc, char** argv) {
  using namespace ohprl;
  int profile_workers = 0;
  for (int i = 1; i < argc; ++i) {  // e.g. systems.learner.params.batch_blocks=4
    const std::string arg = argv[i];
    if (arg.rfind("--profile=", 0) == 0) {
      profile_workers = std::atoi(arg.c_str() + 10);
    } else {
      user_overrides.push_back(parse_override(arg));
    }
  }
  if (profile_workers > 0) {  // the tbb learner alone, long enough for perf record to sample
    Learner learner("profile", "tbb", profile_workers);
    const double s = seconds([&] { learner.run->run(500); });
    std::printf("500 steps on %d workers: %.2f ms per step\n", profile_workers, s / 500 * 1e3);
    return 0;
  }
  Learner serial("serial", "serial", 1), tbb1("tbb, 1 worker", "tbb", 1),
      tbb2("tbb, 2 workers", "tbb", 2);
  // the same learner with bf16 products (learner_setup precision), where this machine has them
  std::unique_ptr<Learner> bf16_1, bf16_2;
  if (nn::bf16_products_available()) {
    bf16_1 = std::make_unique<Learner>("bf16, tbb, 1 worker", "tbb", 1, "bf16");
    bf16_2 = std::make_unique<Learner>("bf16, tbb, 2 workers", "tbb", 2, "bf16");
  }

  // the step's products, recorded on the serial executor (it runs every system on this thread)
  std::vector<nn::GemmShape> shapes;
  {
    nn::GemmRecorder recorder;
    serial.run->run(1);
    shapes = recorder.shapes();
  }
  nn::GemmReplay replay(shapes);
  replay.run();
  // a second copy, replayed on another thread at the same time: what the products cost each
  // core while both cores run them (the fair reference for two workers is half of that)
  nn::GemmReplay other(shapes);
  other.run();
  // the same products in bf16 (each with its conversions), the bf16 learners' yardstick
  std::vector<nn::GemmShape> bf16_shapes = shapes;
  for (nn::GemmShape& g : bf16_shapes) {
    if (g.single_precision) g.precision = nn::Precision::bf16;
  }
  nn::GemmReplay replay_bf16(bf16_shapes);
  if (bf16_1) replay_bf16.run();
  // the same products on every backend the build has (the learners run on the active one)
  const nn::GemmBackend active = nn::gemm_backend();
  const std::vector<nn::GemmBackend> backends = nn::available_gemm_backends();
  std::vector<std::vector<double>> t_backend(backends.size());

  // batch-1 inference: the actor's mean action on one observation, tape reused
  const ActorNetwork& net = serial.run->world().resource<ActorNetwork>();
  const nn::Matrix<float> one_obs = nn::Matrix<float>::Random(kObservation, 1);
  nn::Matrix<float> action;
  nn::MlpTape<float> tape;
  net.policy.mean_action(net.params, one_obs, action, tape);

  std::vector<double> t_serial, t_tbb1, t_tbb2, t_infer, t_pair, t_bf16_1, t_bf16_2, t_gemm_bf16;
  for (int round = 0; round < kRounds; ++round) {
    t_serial.push_back(seconds([&] { serial.run->run(kStepsPerRound); }) / kStepsPerRound);
    t_tbb1.push_back(seconds([&] { tbb1.run->run(kStepsPerRound); }) / kStepsPerRound);
    t_tbb2.push_back(seconds([&] { tbb2.run->run(kStepsPerRound); }) / kStepsPerRound);
    if (bf16_1) {
      const DeferredSignals deferred;
      t_gemm_bf16.push_back(seconds([&] {
                              for (int i = 0; i < kStepsPerRound; ++i) replay_bf16.run();
                            }) /
                            kStepsPerRound);
    }
    if (bf16_1) {
      t_bf16_1.push_back(seconds([&] { bf16_1->run->run(kStepsPerRound); }) / kStepsPerRound);
      t_bf16_2.push_back(seconds([&] { bf16_2->run->run(kStepsPerRound); }) / kStepsPerRound);
    }
    for (std::size_t b = 0; b < backends.size(); ++b) {
      nn::set_gemm_backend(backends[b]);
      // the products alone, with signals held back as the learner's update systems hold them
      // (engine/core/deferred_signals.h): no per-product masking in the reference either
      const DeferredSignals deferred;
      t_backend[b].push_back(seconds([&] {
                               for (int i = 0; i < kStepsPerRound; ++i) replay.run();
                             }) /
                             kStepsPerRound);
    }
    nn::set_gemm_backend(active);
    double t_other = 0, t_this = 0;
    std::thread beside([&] {
      const DeferredSignals deferred;
      t_other = seconds([&] {
        for (int i = 0; i < kStepsPerRound; ++i) other.run();
      });
    });
    {
      const DeferredSignals deferred;
      t_this = seconds([&] {
        for (int i = 0; i < kStepsPerRound; ++i) replay.run();
      });
    }
    beside.join();
    t_pair.push_back(std::max(t_this, t_other) / kStepsPerRound);
    constexpr int kCalls = 2000;
    t_infer.push_back(seconds([&] {
                        for (int i = 0; i < kCalls; ++i) {
                          net.policy.mean_action(net.params, one_obs, action, tape);
                        }
                      }) /
                      kCalls);
  }
  const double serial_s = median(t_serial), tbb1_s = median(t_tbb1), tbb2_s = median(t_tbb2),
               gemm_s = median(t_backend[std::find(backends.begin(), backends.end(), active) -
                                         backends.begin()]),
               infer_s = median(t_infer);
  const double flops = replay.flops();

  std::printf(
      "\nOHP-RL learner step at the reference size (obs %d, actions %d, 256x256 + "
      "LayerNorm, 2 critics, gate 256x256, batch 256 = 128 + 128, 2 critic updates)\n",
      kObservation, kAction);
  std::printf("%zu GEMMs per step, %.3f GFLOP per step; medians of %d rounds of %d steps\n",
              shapes.size(), flops / 1e9, kRounds, kStepsPerRound);
  std::printf("matrix products on: %s (OHPRL_GEMM chooses; this build has",
              nn::gemm_backend_name(active));
  for (nn::GemmBackend b : backends) std::printf(" %s", nn::gemm_backend_name(b));
  std::printf(")\n\n");
  std::printf("%-26s %10s %10s %14s\n", "", "ms/step", "GFLOP/s", "x GEMM alone");
  const auto row = [&](const char* label, double s) {
    std::printf("%-26s %10.2f %10.1f %14.2f\n", label, 1e3 * s, flops / s / 1e9, s / gemm_s);
  };
  for (std::size_t b = 0; b < backends.size(); ++b) {
    const std::string label = std::string("GEMMs alone, ") + nn::gemm_backend_name(backends[b]);
    row(label.c_str(), median(t_backend[b]));
  }
  row("GEMMs, each of 2 at once", median(t_pair));
  row("serial executor", serial_s);
  row("tbb, 1 worker", tbb1_s);
  row("tbb, 2 workers", tbb2_s);
  const double bf16_1_s = bf16_1 ? median(t_bf16_1) : 0, bf16_2_s = bf16_2 ? median(t_bf16_2) : 0;
  if (bf16_1) {
    const double gemm_bf16_s = median(t_gemm_bf16);
    std::printf("%-26s %10.2f %10.1f %14.2f\n", "GEMMs alone, bf16", 1e3 * gemm_bf16_s,
                flops / gemm_bf16_s / 1e9, 1.0);
    const auto bf16_row = [&](const char* label, double s) {
      std::printf("%-26s %10.2f %10.1f %14.2f\n", label, 1e3 * s, flops / s / 1e9, s / gemm_bf16_s);
    };
    bf16_row("bf16, tbb, 1 worker", bf16_1_s);
    bf16_row("bf16, tbb, 2 workers", bf16_2_s);
  } else {
    std::printf("bf16: no bf16 products on this machine (%s)\n",
                std::getenv("OHPRL_BF16") != nullptr ? "OHPRL_BF16=off" : "no AVX-512 BF16");
  }
  // issue 18's goals; the 2-worker step against its GEMMs split evenly over the two cores
  std::printf("\none worker vs its GEMMs alone:  %.2fx (goal within 1.3x)  %s\n", tbb1_s / gemm_s,
              verdict(tbb1_s / gemm_s <= 1.3));
  std::printf("2 workers vs half its GEMMs:   %.2fx (goal within 1.3x)  %s\n",
              tbb2_s / (gemm_s / 2), verdict(tbb2_s / (gemm_s / 2) <= 1.3));
  std::printf("2 workers:                     %.2f ms (goal 6 ms or less)  %s\n", 1e3 * tbb2_s,
              verdict(tbb2_s <= 6e-3));
  std::printf("2 workers vs 1:                %.2fx faster\n", tbb1_s / tbb2_s);
  std::printf("batch-1 policy inference:      %.2f us (goal under 15 us)  %s\n", 1e6 * infer_s,
              verdict(infer_s < 15e-6));
  if (bf16_1) {  // issue 37's goals
    std::printf("bf16, 1 worker:                %.2f ms, %.2fx fp32's (goal 4.5 ms or less)  %s\n",
                1e3 * bf16_1_s, tbb1_s / bf16_1_s, verdict(bf16_1_s <= 4.5e-3));
    std::printf("bf16, 2 workers:               %.2f ms, %.2fx fp32's (goal 3.3 ms or less)  %s\n",
                1e3 * bf16_2_s, tbb2_s / bf16_2_s, verdict(bf16_2_s <= 3.3e-3));
  }

  std::printf("\nwhere a step's time goes (mean ms per run, over all rounds)\n");
  std::printf("%-18s %14s %14s %9s\n", "system", "tbb, 1 worker", "tbb, 2 workers", "speedup");
  const Schedule& schedule = tbb1.run->schedule();
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const double one = tbb1.profiler.system(i).mean_ns() / 1e6;
    const double two = tbb2.profiler.system(i).mean_ns() / 1e6;
    std::printf("%-18s %14.3f %14.3f %8.2fx\n", schedule.entry(i).name.c_str(), one, two,
                two > 0 ? one / two : 0.0);
  }

  print_shapes(shapes);

  const double torch_ms = torch_step_ms();
  const double torch_bf16_ms = bf16_1 && torch_ms > 0 ? torch_step_ms(true) : -1;
  if (torch_ms > 0 && bf16_1) {  // the fair reference: the faster of PyTorch's two precisions
    const double best = torch_bf16_ms > 0 ? std::min(torch_ms, torch_bf16_ms) : torch_ms;
    std::printf("\nPyTorch step, one thread:      fp32 %.2f ms, bf16 autocast %.2f ms\n", torch_ms,
                torch_bf16_ms);
    std::printf("  ohprl bf16, 1 worker:        %.2fx faster than the better\n",
                best / (1e3 * bf16_1_s));
    std::printf(
        "  ohprl bf16, 2 workers:       %.2fx faster than the better (goal at least 6x)  %s\n",
        best / (1e3 * bf16_2_s), verdict(best / (1e3 * bf16_2_s) >= 6.0));
  }
  if (torch_ms > 0) {
    const double one = torch_ms / (1e3 * tbb1_s), two = torch_ms / (1e3 * tbb2_s);
    std::printf("\nPyTorch step, one thread:      %.2f ms\n", torch_ms);
    std::printf("  ohprl, 1 worker:             %.2fx faster (goal at least 4x)  %s\n", one,
                verdict(one >= 4.0));
    std::printf("  ohprl, 2 workers:            %.2fx faster (goal at least 9x)  %s\n", two,
                verdict(two >= 9.0));
  }
  return 0;
}
