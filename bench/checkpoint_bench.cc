// The cost of checksums on a checkpoint (issue 17: under 10% of writing it). A checkpoint-sized
// file (10.5 MB: a 30000-step run's replay buffers, f64, and its networks, f32, in 60 tensors, as
// runs/*/checkpoint.safetensors of Push Ball) is written and read back with and without its
// CRC-32Cs, in interleaved rounds so that the machine's noise falls on both alike (medians over
// rounds). Writing includes what every checkpoint pays: the fsync of the file and of its
// directory. Prints the times, the ratios and the CRC's own throughput.
//   ./build/release/bench/checkpoint_bench [DIR]     (DIR: where to write; default /tmp)
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "engine/core/crc32c.h"
#include "engine/nn/safetensors.h"

namespace ohprl {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kRounds = 15;

std::vector<nn::TensorRecord> checkpoint_like() {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  std::vector<nn::TensorRecord> tensors;
  // replay: observations, next observations, actions, rewards, ... for 30000 rows
  const std::int64_t rows = 30000;
  const std::vector<std::pair<std::string, std::int64_t>> replay = {
      {"online.observation", 12},  {"online.next_observation", 12},
      {"online.action", 3},        {"online.reward", 1},
      {"online.done", 1},          {"preference.observation", 4},
      {"preference.preferred", 3}, {"preference.weak", 3}};
  for (const auto& [name, width] : replay) {
    std::vector<double> values(static_cast<std::size_t>(rows * width));
    for (double& v : values) v = normal(rng);
    tensors.push_back(nn::tensor(name, values, {rows, width}));
  }
  // networks: 2 critics, target critics, actor, gate, 256x256 with their Adam moments
  for (int n = 0; n < 52; ++n) {
    std::vector<float> values(n % 2 == 0 ? 256 * 64 : 256);
    for (float& v : values) v = static_cast<float>(normal(rng));
    tensors.push_back(nn::tensor("net." + std::to_string(n), values));
  }
  return tensors;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds_of(const std::function<void()>& f) {
  const auto start = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int main_bench(const std::string& dir) {
  const std::vector<nn::TensorRecord> tensors = checkpoint_like();
  std::size_t bytes = 0;
  for (const nn::TensorRecord& t : tensors) bytes += t.bytes.size();
  const std::string with = dir + "/ohprl-bench-checksummed.safetensors";
  const std::string without = dir + "/ohprl-bench-plain.safetensors";
  const std::map<std::string, std::string> metadata = {{"format", "ohprl-checkpoint"}};
  std::vector<double> write_with, write_without, read_with, read_without, crc;
  for (int round = 0; round < kRounds; ++round) {
    write_without.push_back(seconds_of(
        [&] { nn::write_safetensors(without, tensors, metadata, nn::Checksums::skip); }));
    write_with.push_back(seconds_of([&] { nn::write_safetensors(with, tensors, metadata); }));
    read_without.push_back(seconds_of([&] { (void)nn::SafetensorsFile(without); }));
    read_with.push_back(seconds_of([&] { (void)nn::SafetensorsFile(with); }));
    crc.push_back(seconds_of([&] {
      std::uint32_t c = 0;
      for (const nn::TensorRecord& t : tensors) c = crc32c(t.bytes.data(), t.bytes.size(), c);
      if (c == 1) std::printf(" ");  // keep it
    }));
  }
  std::filesystem::remove(with);
  std::filesystem::remove(without);
  const double ww = median(write_with), wo = median(write_without);
  const double rw = median(read_with), ro = median(read_without);
  std::printf("checkpoint of %.1f MB in %zu tensors, %d interleaved rounds, medians, in %s\n",
              static_cast<double>(bytes) / 1e6, tensors.size(), kRounds, dir.c_str());
  std::printf("write (with fsync)  plain %7.2f ms  checksummed %7.2f ms  ratio %.3f\n", 1e3 * wo,
              1e3 * ww, ww / wo);
  std::printf("read                plain %7.2f ms  checksummed %7.2f ms  ratio %.3f\n", 1e3 * ro,
              1e3 * rw, rw / ro);
  std::printf("crc32c alone        %7.2f ms (%.1f GB/s): %.1f%% of the plain write\n",
              1e3 * median(crc), static_cast<double>(bytes) / median(crc) / 1e9,
              100.0 * median(crc) / wo);
  std::printf("goal: checksummed write under 1.10x the plain one: %s\n",
              ww / wo < 1.10 ? "met" : "NOT met");
  return 0;
}

}  // namespace
}  // namespace ohprl

int main(int argc, char** argv) {
  return ohprl::main_bench(argc > 1 ? argv[1] : "/tmp");
}
