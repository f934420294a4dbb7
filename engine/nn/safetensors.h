// The safetensors format (https://github.com/huggingface/safetensors): an 8-byte little-endian
// header length N, N bytes of JSON {"name": {"dtype", "shape", "data_offsets": [begin, end]},
// "__metadata__": {string: string}}, then the raw little-endian tensor bytes. Python's
// safetensors and numpy read it. Writing is atomic (temporary file, fsync, rename); reading
// checks every offset and size and fails with a message naming the file.
//
// Checksums: ohprl writes a CRC-32C of every tensor (its dtype, shape and bytes) into the
// metadata, in the tensors' name order, as "crc32c.tensors", and one of the rest of the header
// (the other metadata entries and the tensor names) as "crc32c"; other safetensors readers see
// plain metadata. Reading a file
// that has them verifies all of them, so a flipped bit anywhere, header or data, is refused with
// the file and the tensor named. A file with none (an older ohprl's, or another tool's) is read
// as it is.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ohprl::nn {

enum class DType { f32, f64, i64, u8 };

[[nodiscard]] const char* to_string(DType dtype);
[[nodiscard]] std::size_t dtype_size(DType dtype);

struct TensorRecord {
  std::string name;
  DType dtype = DType::f32;
  std::vector<std::int64_t> shape;
  std::vector<unsigned char> bytes;  // little-endian, row-major (C order)
};

/// Helpers to build records from typed data.
TensorRecord tensor(std::string name, const std::vector<float>& values,
                    std::vector<std::int64_t> shape = {});
TensorRecord tensor(std::string name, const std::vector<double>& values,
                    std::vector<std::int64_t> shape = {});
TensorRecord tensor(std::string name, const std::vector<std::int64_t>& values,
                    std::vector<std::int64_t> shape = {});

enum class Checksums { write, skip };

/// Writes the tensors and metadata to `path` atomically, with their checksums (`skip`: without,
/// as an older ohprl did; for benchmarks and compatibility tests). Throws RuntimeError on
/// failure, and std::invalid_argument for metadata keys that are the checksums'.
void write_safetensors(const std::string& path, const std::vector<TensorRecord>& tensors,
                       const std::map<std::string, std::string>& metadata,
                       Checksums checksums = Checksums::write);

class SafetensorsFile {
 public:
  /// Reads and validates the whole file. Throws RuntimeError naming the file and what is wrong
  /// (truncated, bad header, overlapping or out-of-range tensors, wrong sizes, a checksum that
  /// does not match).
  explicit SafetensorsFile(const std::string& path);

  /// Whether the file carried checksums (and so passed them); metadata() leaves them out.
  [[nodiscard]] bool checksummed() const noexcept { return checksummed_; }

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::map<std::string, std::string>& metadata() const noexcept {
    return metadata_;
  }
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> names() const;
  [[nodiscard]] const TensorRecord& record(const std::string& name) const;

  /// The tensor's values; throws when the name is missing or dtype or size differ from what the
  /// caller expects (`expected_size` 0: any).
  [[nodiscard]] std::vector<float> f32(const std::string& name, std::size_t expected_size) const;
  [[nodiscard]] std::vector<double> f64(const std::string& name, std::size_t expected_size) const;
  [[nodiscard]] std::vector<std::int64_t> i64(const std::string& name,
                                              std::size_t expected_size) const;

 private:
  void verify_checksums();
  std::string path_;
  std::map<std::string, std::string> metadata_;
  std::vector<TensorRecord> tensors_;
  bool checksummed_ = false;
};

/// For ohprl's own file kinds: the metadata says which kind (`format`) and version a file is.
/// `what` names the kind in messages ("a reward classifier").
struct FileKind {
  std::string format;
  int version = 1;
  std::string what;
  /// Throws RuntimeError "<path>: not <what> (...)" or "<path>: format version N of <what>, this
  /// ohprl reads version M" unless the file is of this kind and version.
  void check(const SafetensorsFile& file) const;
  /// The metadata value of `key`; throws RuntimeError "<path>: not <what> (no 'key' ...)".
  [[nodiscard]] const std::string& metadata(const SafetensorsFile& file,
                                            const std::string& key) const;
};

}  // namespace ohprl::nn
