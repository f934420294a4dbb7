// The safetensors reader and writer: CRC-32C against its published check value and a bitwise
// reference; every single flipped bit of a checksummed file is refused, naming the tensor when
// the flip is in its data; files without checksums (an older ohprl's) still read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/core/crc32c.h"
#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"

namespace ohprl::nn {
namespace {

namespace fs = std::filesystem;

// the definition, a bit at a time
std::uint32_t reference_crc32c(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82f63b78u : c >> 1;
  }
  return ~c;
}

TEST(Crc32c, MatchesItsCheckValueAndTheDefinitionAtEveryLengthAndAlignment) {
  EXPECT_EQ(crc32c("123456789", 9), 0xe3069283u);
  EXPECT_EQ(crc32c("", 0), 0u);
  std::mt19937 rng(7);
  std::vector<unsigned char> bytes(300);
  for (unsigned char& b : bytes) b = static_cast<unsigned char>(rng());
  for (std::size_t offset = 0; offset < 9; ++offset) {
    for (std::size_t n = 0; n + offset <= bytes.size(); n += 7) {
      const unsigned char* p = bytes.data() + offset;
      ASSERT_EQ(crc32c(p, n), reference_crc32c(p, n)) << "offset " << offset << " size " << n;
      // continued in two pieces
      ASSERT_EQ(crc32c(p + n / 3, n - n / 3, crc32c(p, n / 3)), reference_crc32c(p, n));
    }
  }
}

class Safetensors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ohprl-st-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::vector<TensorRecord> small() {
    return {tensor("a", std::vector<float>{1.5f, -2.0f, 3.25f}),
            tensor("b.weights", std::vector<double>{0.1, 0.2, 0.3, 0.4}, {2, 2}),
            tensor("c", std::vector<std::int64_t>{7, 8})};
  }
  static std::string bytes_of(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(Safetensors, EveryFlippedBitAnywhereIsRefused) {
  const std::string good = path("good.safetensors");
  write_safetensors(good, small(), {{"format", "test"}, {"version", "1"}});
  const SafetensorsFile read(good);
  EXPECT_TRUE(read.checksummed());
  EXPECT_EQ(read.metadata().size(), 2u);  // the checksums are not the caller's metadata
  EXPECT_EQ(read.f64("b.weights", 4)[3], 0.4);

  const std::string original = bytes_of(good);
  const std::string damaged = path("damaged.safetensors");
  std::size_t refused = 0, naming_the_tensor = 0, in_data = 0;
  std::uint64_t header = 0;
  for (int i = 7; i >= 0; --i) header = (header << 8) | static_cast<unsigned char>(original[i]);
  for (std::size_t byte = 0; byte < original.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = original;
      flipped[byte] = static_cast<char>(flipped[byte] ^ (1 << bit));
      std::ofstream(damaged, std::ios::binary | std::ios::trunc) << flipped;
      try {
        const SafetensorsFile f(damaged);
        ADD_FAILURE() << "bit " << bit << " of byte " << byte << " ('" << original[byte]
                      << "') was not noticed";
      } catch (const RuntimeError& e) {
        ++refused;
        const std::string message = e.what();
        EXPECT_NE(message.find(damaged), std::string::npos) << message;
        if (byte >= 8 + header) {
          ++in_data;
          if (message.find("fails its checksum") != std::string::npos &&
              message.find("tensor '") != std::string::npos) {
            ++naming_the_tensor;
          }
        }
      }
    }
  }
  EXPECT_EQ(refused, 8 * original.size());
  EXPECT_EQ(naming_the_tensor, in_data);  // a flip in a tensor's bytes names it
  EXPECT_EQ(in_data, 8u * (12 + 32 + 16));
}

TEST_F(Safetensors, ADamagedTensorIsNamed) {
  const std::string file = path("f.safetensors");
  write_safetensors(file, small(), {});
  std::string bytes = bytes_of(file);
  bytes[bytes.size() - 20] ^= 0x10;  // inside b.weights (c is the last 16 bytes)
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  try {
    const SafetensorsFile f(file);
    FAIL() << "a damaged tensor was read";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(file + ": tensor 'b.weights' fails its checksum"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(Safetensors, AFileWithoutChecksumsStillReads) {
  const std::string file = path("old.safetensors");
  write_safetensors(file, small(), {{"format", "test"}}, Checksums::skip);
  const SafetensorsFile f(file);
  EXPECT_FALSE(f.checksummed());
  EXPECT_EQ(f.i64("c", 2)[1], 8);
  EXPECT_THROW(write_safetensors(file, small(), {{"crc32c.tensors", "0"}}), std::invalid_argument);
  // a caller's key that only starts like the checksums' is the caller's
  write_safetensors(file, small(), {{"crc32c_algorithm", "theirs"}});
  const SafetensorsFile theirs(file);
  EXPECT_TRUE(theirs.checksummed());
  EXPECT_EQ(theirs.metadata().at("crc32c_algorithm"), "theirs");
}

}  // namespace
}  // namespace ohprl::nn
