#include "engine/pipeline/params.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>

namespace ohprl {
namespace param_detail {
namespace {

// what the user wrote, for "got ..." in messages
std::string shown(const ConfigNode& node) {
  if (node.is_scalar())
    return node.quoted() ? "the quoted string \"" + node.scalar() + "\""
                         : "'" + node.scalar() + "'";
  return node.kind_name();
}

const std::string& plain_scalar(const ConfigNode& node, const std::string& key,
                                const char* wanted) {
  if (!node.is_scalar() || node.quoted()) {
    throw ConfigError(node.mark(), key, std::string("expected ") + wanted + ", got " + shown(node));
  }
  return node.scalar();
}

}  // namespace

void fail_kind(const ConfigNode& node, const std::string& key, const char* wanted) {
  throw ConfigError(node.mark(), key, std::string("expected ") + wanted + ", got " + shown(node));
}

bool read_bool(const ConfigNode& node, const std::string& key) {
  const std::string& text = plain_scalar(node, key, "true or false");
  if (auto value = parse_bool(text)) return *value;
  fail_kind(node, key, "true or false");
}

std::int64_t read_signed(const ConfigNode& node, const std::string& key, std::int64_t lo,
                         std::int64_t hi) {
  const std::string& text = plain_scalar(node, key, "an integer");
  auto value = parse_int64(text);
  if (!value) fail_kind(node, key, "an integer");
  if (*value < lo || *value > hi) {
    throw ConfigError(node.mark(), key, "integer " + text + " does not fit this field");
  }
  return *value;
}

std::uint64_t read_unsigned(const ConfigNode& node, const std::string& key, std::uint64_t hi) {
  const std::string& text = plain_scalar(node, key, "a non-negative integer");
  auto value = parse_uint64(text);
  if (!value) fail_kind(node, key, "a non-negative integer");
  if (*value > hi)
    throw ConfigError(node.mark(), key, "integer " + text + " does not fit this field");
  return *value;
}

double read_double(const ConfigNode& node, const std::string& key) {
  const std::string& text = plain_scalar(node, key, "a number");
  auto value = parse_double(text);
  if (!value) {
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    const bool non_finite = end == text.c_str() + text.size() || text == ".inf" ||
                            text == "-.inf" || text == ".nan" || text == ".NaN";
    fail_kind(node, key, non_finite ? "a finite number" : "a number");
  }
  return *value;
}

std::string read_string(const ConfigNode& node, const std::string& key) {
  if (!node.is_scalar()) fail_kind(node, key, "a string");
  return node.scalar();
}

}  // namespace param_detail

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string suggest_name(const std::string& wrong, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, wrong.size() / 3) + 1;
  for (const std::string& name : known) {
    const std::size_t d = edit_distance(wrong, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best;
}

std::string unknown_name_message(const char* what, const std::string& wrong,
                                 const std::vector<std::string>& known) {
  std::string text = std::string("unknown ") + what + " '" + wrong + "'";
  const std::string nearest = suggest_name(wrong, known);
  if (!nearest.empty()) text += "; did you mean '" + nearest + "'?";
  text += " (known: ";
  for (std::size_t i = 0; i < known.size(); ++i) text += (i ? ", " : "") + known[i];
  return text + (known.empty() ? "none)" : ")");
}

ParamReader::ParamReader(const ConfigNode* map, std::string path, SourceMark owner)
    : map_(map), path_(std::move(path)), owner_(std::move(owner)) {
  if (map_ != nullptr && !map_->is_map()) param_detail::fail_kind(*map_, path_, "a map");
}

void ParamReader::finish() const {
  if (map_ == nullptr) return;
  for (const ConfigNode::Entry& entry : map_->entries()) {
    if (std::find(known_.begin(), known_.end(), entry.key) != known_.end()) continue;
    const std::string key = path_.empty() ? entry.key : path_ + "." + entry.key;
    throw ConfigError(entry.key_mark, key, unknown_name_message("key", entry.key, known_));
  }
}

void ParamWriter::key(const char* name) {
  out_ << YAML::Key << name << YAML::Value;
}

void ParamWriter::scalar(const std::string& text, bool is_string) {
  if (is_string && looks_like_non_string(text)) {
    out_ << YAML::DoubleQuoted << text;
  } else {
    out_ << text;
  }
}

void ParamWriter::begin_map() {
  out_ << YAML::BeginMap;
}
void ParamWriter::end_map() {
  out_ << YAML::EndMap;
}
void ParamWriter::begin_list(bool flow) {
  if (flow) out_ << YAML::Flow;
  out_ << YAML::BeginSeq;
}
void ParamWriter::end_list() {
  out_ << YAML::EndSeq;
}

}  // namespace ohprl
