#include "engine/nn/safetensors.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/core/crc32c.h"
#include "engine/core/errors.h"
#include "engine/core/text_format.h"

namespace ohprl::nn {
namespace {

static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE 754 floats");
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "safetensors data is little-endian");

template <class T>
TensorRecord make(std::string name, DType dtype, const std::vector<T>& values,
                  std::vector<std::int64_t> shape) {
  TensorRecord r;
  r.name = std::move(name);
  r.dtype = dtype;
  r.shape = shape.empty() ? std::vector<std::int64_t>{static_cast<std::int64_t>(values.size())}
                          : std::move(shape);
  const auto count = std::accumulate(r.shape.begin(), r.shape.end(), std::int64_t{1},
                                     std::multiplies<std::int64_t>());
  if (count != static_cast<std::int64_t>(values.size())) {
    throw std::logic_error("tensor '" + r.name + "': shape does not match its values");
  }
  r.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(r.bytes.data(), values.data(), r.bytes.size());  // x86: LE
  return r;
}

DType parse_dtype(const std::string& text, const std::string& where) {
  if (text == "F32") return DType::f32;
  if (text == "F64") return DType::f64;
  if (text == "I64") return DType::i64;
  if (text == "U8") return DType::u8;
  throw RuntimeError(where + ": unsupported dtype '" + text + "'");
}

template <class T>
std::vector<T> values_of(const TensorRecord& r, DType want, std::size_t expected,
                         const std::string& file) {
  if (r.dtype != want) {
    throw RuntimeError(file + ": tensor '" + r.name + "' is " + to_string(r.dtype) + ", expected " +
                       to_string(want));
  }
  const std::size_t count = r.bytes.size() / sizeof(T);
  if (expected != 0 && count != expected) {
    throw RuntimeError(file + ": tensor '" + r.name + "' has " + std::to_string(count) +
                       " values, expected " + std::to_string(expected) +
                       " (a checkpoint of a different configuration?)");
  }
  std::vector<T> out(count);
  if (count > 0) std::memcpy(out.data(), r.bytes.data(), r.bytes.size());
  return out;
}

// two entries, so that a flip in one's key leaves the other to say the file had checksums (one
// entry per tensor would be as safe, but the header's JSON parse costs more than the CRCs)
constexpr const char* kHeaderChecksum = "crc32c";
constexpr const char* kTensorChecksums = "crc32c.tensors";  // the tensors', in name order

bool is_checksum_key(const std::string& key) {
  return key == kHeaderChecksum || key == kTensorChecksums;
}

std::string hex(std::uint32_t value) {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", value);
  return text;
}

// a tensor's: its dtype and shape, then its bytes
std::uint32_t tensor_checksum(const TensorRecord& t) {
  const std::string dtype = to_string(t.dtype);
  std::uint32_t c = crc32c(dtype.data(), dtype.size());
  for (const std::int64_t d : t.shape) c = crc32c(&d, sizeof d, c);
  return crc32c(t.bytes.data(), t.bytes.size(), c);
}

// the rest of the header: every metadata entry but the checksums, and the tensors' names
// (sorted: the checksum does not depend on how a JSON reader orders them)
std::uint32_t header_checksum(const std::map<std::string, std::string>& metadata,
                              std::vector<std::string> names) {
  std::uint32_t c = 0;
  const char nul = '\0';
  for (const auto& [k, v] : metadata) {
    if (is_checksum_key(k)) continue;
    c = crc32c(k.data(), k.size(), c);
    c = crc32c(&nul, 1, c);
    c = crc32c(v.data(), v.size(), c);
    c = crc32c(&nul, 1, c);
  }
  std::sort(names.begin(), names.end());
  for (const std::string& n : names) {
    c = crc32c(n.data(), n.size(), c);
    c = crc32c(&nul, 1, c);
  }
  return c;
}

}  // namespace

const char* to_string(DType dtype) {
  switch (dtype) {
    case DType::f32:
      return "F32";
    case DType::f64:
      return "F64";
    case DType::i64:
      return "I64";
    case DType::u8:
      return "U8";
  }
  return "?";
}

std::size_t dtype_size(DType dtype) {
  switch (dtype) {
    case DType::f32:
      return 4;
    case DType::f64:
      return 8;
    case DType::i64:
      return 8;
    case DType::u8:
      return 1;
  }
  return 0;
}

TensorRecord tensor(std::string name, const std::vector<float>& values,
                    std::vector<std::int64_t> shape) {
  return make(std::move(name), DType::f32, values, std::move(shape));
}
TensorRecord tensor(std::string name, const std::vector<double>& values,
                    std::vector<std::int64_t> shape) {
  return make(std::move(name), DType::f64, values, std::move(shape));
}
TensorRecord tensor(std::string name, const std::vector<std::int64_t>& values,
                    std::vector<std::int64_t> shape) {
  return make(std::move(name), DType::i64, values, std::move(shape));
}

void write_safetensors(const std::string& path, const std::vector<TensorRecord>& tensors,
                       const std::map<std::string, std::string>& given, Checksums checksums) {
  std::map<std::string, std::string> metadata = given;
  for (const auto& [k, v] : given) {
    if (is_checksum_key(k)) {
      throw std::invalid_argument(path + ": metadata key '" + k + "' is the checksums'");
    }
  }
  if (checksums == Checksums::write) {
    std::vector<std::string> names;
    std::vector<std::pair<std::string, std::uint32_t>> sums;
    for (const TensorRecord& t : tensors) {
      names.push_back(t.name);
      sums.emplace_back(t.name, tensor_checksum(t));
    }
    std::sort(sums.begin(), sums.end());
    std::string list;
    for (const auto& [name, sum] : sums) list += (list.empty() ? "" : " ") + hex(sum);
    metadata[kTensorChecksums] = list;
    metadata[kHeaderChecksum] = hex(header_checksum(given, names));
  }
  std::string header = "{";
  if (!metadata.empty()) {
    header += "\"__metadata__\":{";
    bool first = true;
    for (const auto& [k, v] : metadata) {
      header += (first ? "" : ",") + json_quote(k) + ":" + json_quote(v);
      first = false;
    }
    header += "}";
  }
  std::size_t offset = 0;
  for (const TensorRecord& t : tensors) {
    if (header.size() > 1) header += ",";
    header += json_quote(t.name) + ":{\"dtype\":\"" + to_string(t.dtype) + "\",\"shape\":[";
    for (std::size_t i = 0; i < t.shape.size(); ++i) {
      header += (i ? "," : "") + std::to_string(t.shape[i]);
    }
    header += "],\"data_offsets\":[" + std::to_string(offset) + "," +
              std::to_string(offset + t.bytes.size()) + "]}";
    offset += t.bytes.size();
  }
  header += "}";
  while (header.size() % 8 != 0) header += ' ';  // the data starts 8-byte aligned
  std::string out(8, '\0');
  const std::uint64_t n = header.size();
  for (int i = 0; i < 8; ++i)
    out[static_cast<std::size_t>(i)] = static_cast<char>((n >> (8 * i)) & 0xff);
  out += header;
  out.reserve(out.size() + offset);
  for (const TensorRecord& t : tensors) out.append(t.bytes.begin(), t.bytes.end());
  write_file_atomically(path, out);
}

SafetensorsFile::SafetensorsFile(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeError("cannot open '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string data = buffer.str();
  if (data.size() < 8) throw RuntimeError(path + ": truncated (no header length)");
  std::uint64_t n = 0;
  for (int i = 7; i >= 0; --i)
    n = (n << 8) | static_cast<unsigned char>(data[static_cast<std::size_t>(i)]);
  if (n > data.size() - 8) {
    throw RuntimeError(path + ": truncated (header of " + std::to_string(n) + " bytes, file of " +
                       std::to_string(data.size()) + ")");
  }
  const std::size_t start = 8 + static_cast<std::size_t>(n);
  const std::size_t available = data.size() - start;
  const std::string text = data.substr(8, static_cast<std::size_t>(n));
  if (text.find_first_not_of(" \t\r\n") == std::string::npos ||
      text[text.find_first_not_of(" \t\r\n")] != '{' ||
      text[text.find_last_not_of(" \t\r\n")] != '}') {
    // the padding after the object is spaces: anything else there is damage too
    throw RuntimeError(path + ": corrupted header (not a JSON object)");
  }
  YAML::Node header;
  try {
    header = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw RuntimeError(path + ": corrupted header (" + e.msg + ")");
  }
  if (!header.IsMap()) throw RuntimeError(path + ": corrupted header (not a JSON object)");
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  try {
    for (auto it = header.begin(); it != header.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      if (name == "__metadata__") {
        for (auto m = it->second.begin(); m != it->second.end(); ++m) {
          metadata_[m->first.as<std::string>()] = m->second.as<std::string>();
        }
        continue;
      }
      const std::string where = path + ": tensor '" + name + "'";
      if (has(name)) throw RuntimeError(where + " appears twice");
      if (!it->second["dtype"] || !it->second["shape"] || !it->second["data_offsets"] ||
          !it->second["shape"].IsSequence() || it->second["data_offsets"].size() != 2) {
        throw RuntimeError(where + ": needs dtype, shape and two data_offsets");
      }
      TensorRecord r;
      r.name = name;
      r.dtype = parse_dtype(it->second["dtype"].as<std::string>(), where);
      std::uint64_t count = 1;
      for (const YAML::Node& d : it->second["shape"]) {
        const auto dim = d.as<std::int64_t>();
        if (dim < 0) throw RuntimeError(where + ": negative dimension");
        if (dim != 0 && count > available / static_cast<std::uint64_t>(dim)) {
          throw RuntimeError(where + ": shape larger than the file");
        }
        r.shape.push_back(dim);
        count *= static_cast<std::uint64_t>(dim);
      }
      const auto begin = it->second["data_offsets"][0].as<std::uint64_t>();
      const auto end = it->second["data_offsets"][1].as<std::uint64_t>();
      if (end < begin || end > available) {
        throw RuntimeError(where + ": data beyond the end of the file (truncated?)");
      }
      if (end - begin != count * dtype_size(r.dtype)) {
        throw RuntimeError(where + ": " + std::to_string(end - begin) + " bytes for shape of " +
                           std::to_string(count) + " " + to_string(r.dtype) + " values");
      }
      r.bytes.assign(data.begin() + static_cast<std::ptrdiff_t>(start + begin),
                     data.begin() + static_cast<std::ptrdiff_t>(start + end));
      spans.emplace_back(static_cast<std::size_t>(begin), static_cast<std::size_t>(end));
      tensors_.push_back(std::move(r));
    }
  } catch (const YAML::Exception& e) {
    throw RuntimeError(path + ": corrupted header (" + e.msg + ")");
  }
  // the tensors must tile the data exactly: no overlaps, no holes, nothing after the last
  std::sort(spans.begin(), spans.end());
  std::size_t covered = 0;
  for (const auto& [begin, end] : spans) {
    if (begin != covered) {
      throw RuntimeError(path +
                         (begin < covered ? ": overlapping tensors" : ": a gap between tensors"));
    }
    covered = end;
  }
  if (covered != available) {
    throw RuntimeError(path + ": " + std::to_string(available - covered) +
                       " bytes after the last tensor (damaged file?)");
  }
  verify_checksums();
}

void SafetensorsFile::verify_checksums() {
  std::map<std::string, std::string> stored;
  for (auto it = metadata_.begin(); it != metadata_.end();) {
    if (is_checksum_key(it->first)) {
      stored.insert(*it);
      it = metadata_.erase(it);
    } else {
      ++it;
    }
  }
  if (stored.empty()) return;  // an older ohprl's file, or another tool's
  const std::string damaged = " (the file is damaged)";
  const auto header = stored.find(kHeaderChecksum);
  if (header == stored.end()) {
    throw RuntimeError(path_ + ": the header's checksum is missing" + damaged);
  }
  if (header->second != hex(header_checksum(metadata_, names()))) {
    throw RuntimeError(path_ +
                       ": the header fails its checksum (a metadata entry or a tensor's name "
                       "differs from what was written)" +
                       damaged);
  }
  const auto listed = stored.find(kTensorChecksums);
  if (listed == stored.end()) {
    throw RuntimeError(path_ + ": the tensors' checksums are missing" + damaged);
  }
  std::vector<const TensorRecord*> sorted;
  for (const TensorRecord& t : tensors_) sorted.push_back(&t);
  std::sort(sorted.begin(), sorted.end(),
            [](const TensorRecord* a, const TensorRecord* b) { return a->name < b->name; });
  std::istringstream written(listed->second);
  for (const TensorRecord* t : sorted) {
    std::string entry;
    if (!(written >> entry)) {
      throw RuntimeError(path_ + ": tensor '" + t->name + "' has no checksum" + damaged);
    }
    const std::string computed = hex(tensor_checksum(*t));
    if (entry != computed) {
      throw RuntimeError(path_ + ": tensor '" + t->name + "' fails its checksum (crc32c " +
                         computed + ", written " + entry + ")" + damaged);
    }
  }
  std::string extra;
  if (written >> extra) {
    throw RuntimeError(path_ + ": more checksums than tensors" + damaged);
  }
  checksummed_ = true;
}

bool SafetensorsFile::has(const std::string& name) const {
  return std::any_of(tensors_.begin(), tensors_.end(),
                     [&](const TensorRecord& r) { return r.name == name; });
}

std::vector<std::string> SafetensorsFile::names() const {
  std::vector<std::string> out;
  for (const TensorRecord& r : tensors_) out.push_back(r.name);
  return out;
}

const TensorRecord& SafetensorsFile::record(const std::string& name) const {
  for (const TensorRecord& r : tensors_) {
    if (r.name == name) return r;
  }
  throw RuntimeError(path_ + ": no tensor named '" + name +
                     "' (a file of another kind or version?)");
}

std::vector<float> SafetensorsFile::f32(const std::string& name, std::size_t expected) const {
  return values_of<float>(record(name), DType::f32, expected, path_);
}
std::vector<double> SafetensorsFile::f64(const std::string& name, std::size_t expected) const {
  return values_of<double>(record(name), DType::f64, expected, path_);
}
std::vector<std::int64_t> SafetensorsFile::i64(const std::string& name,
                                               std::size_t expected) const {
  return values_of<std::int64_t>(record(name), DType::i64, expected, path_);
}

const std::string& FileKind::metadata(const SafetensorsFile& file, const std::string& key) const {
  auto it = file.metadata().find(key);
  if (it == file.metadata().end()) {
    throw RuntimeError(file.path() + ": not " + what + " (no '" + key + "' in its metadata)");
  }
  return it->second;
}

void FileKind::check(const SafetensorsFile& file) const {
  if (metadata(file, "format") != format) {
    throw RuntimeError(file.path() + ": not " + what + " (format '" + metadata(file, "format") +
                       "')");
  }
  if (metadata(file, "version") != std::to_string(version)) {
    throw RuntimeError(file.path() + ": format version " + metadata(file, "version") + " of " +
                       what + ", this ohprl reads version " + std::to_string(version));
  }
}

}  // namespace ohprl::nn
