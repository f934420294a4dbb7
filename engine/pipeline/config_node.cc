#include "engine/pipeline/config_node.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace ohprl {
namespace {

SourceMark to_mark(const YAML::Mark& mark, const std::string& file) {
  return {file, mark.line + 1, mark.column + 1};
}

ConfigNode convert(const YAML::Node& node, const std::string& file, const SourceMark& fallback) {
  // yaml-cpp gives an empty value the position of the next token: use the key's instead
  const SourceMark mark = node.IsNull() ? fallback : to_mark(node.Mark(), file);
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return ConfigNode::make_scalar(node.Scalar(), mark, node.Tag() == "!");
    case YAML::NodeType::Sequence: {
      ConfigNode out = ConfigNode::make_sequence(mark);
      for (const YAML::Node& item : node) out.items().push_back(convert(item, file, mark));
      return out;
    }
    case YAML::NodeType::Map: {
      ConfigNode out = ConfigNode::make_map(mark);
      for (auto it = node.begin(); it != node.end(); ++it) {
        const SourceMark key_mark = to_mark(it->first.Mark(), file);
        if (!it->first.IsScalar()) {
          throw ConfigError(key_mark, "", "map keys must be plain names");
        }
        const std::string key = it->first.Scalar();
        if (const ConfigNode::Entry* previous = out.find_entry(key)) {
          throw ConfigError(
              key_mark, key,
              "duplicate key (first given at " + previous->key_mark.to_string() + ")");
        }
        out.entries().push_back({key, key_mark, convert(it->second, file, key_mark)});
      }
      return out;
    }
    default:
      return ConfigNode::make_null(mark);
  }
}

ConfigNode parse(const std::string& text, const std::string& file) {
  try {
    const YAML::Node root = YAML::Load(text);
    return convert(root, file, SourceMark{file, 1, 1});
  } catch (const YAML::ParserException& e) {
    throw ConfigError(to_mark(e.mark, file), "", "YAML syntax: " + e.msg);
  }
}

}  // namespace

ConfigNode ConfigNode::make_scalar(std::string value, SourceMark mark, bool quoted) {
  ConfigNode node;
  node.kind_ = Kind::scalar;
  node.scalar_ = std::move(value);
  node.mark_ = std::move(mark);
  node.quoted_ = quoted;
  return node;
}

ConfigNode ConfigNode::make_null(SourceMark mark) {
  ConfigNode node;
  node.mark_ = std::move(mark);
  return node;
}

ConfigNode ConfigNode::make_map(SourceMark mark) {
  ConfigNode node;
  node.kind_ = Kind::map;
  node.mark_ = std::move(mark);
  return node;
}

ConfigNode ConfigNode::make_sequence(SourceMark mark) {
  ConfigNode node;
  node.kind_ = Kind::sequence;
  node.mark_ = std::move(mark);
  return node;
}

ConfigNode ConfigNode::parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError({path, 0, 0}, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

ConfigNode ConfigNode::parse_string(const std::string& text, const std::string& source_name) {
  return parse(text, source_name);
}

const ConfigNode::Entry* ConfigNode::find_entry(std::string_view key) const {
  for (const Entry& entry : entries_) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

const ConfigNode* ConfigNode::find(std::string_view key) const {
  const Entry* entry = find_entry(key);
  return entry ? &entry->value : nullptr;
}

ConfigNode* ConfigNode::find(std::string_view key) {
  for (Entry& entry : entries_) {
    if (entry.key == key) return &entry.value;
  }
  return nullptr;
}

void ConfigNode::set(std::string key, SourceMark key_mark, ConfigNode value) {
  if (kind_ != Kind::map) {
    *this = make_map(key_mark);
  }
  if (ConfigNode* existing = find(key)) {
    *existing = std::move(value);
    return;
  }
  entries_.push_back({std::move(key), std::move(key_mark), std::move(value)});
}

void ConfigNode::set_mark(const SourceMark& mark) {
  mark_ = mark;
  for (ConfigNode& item : items_) item.set_mark(mark);
  for (Entry& entry : entries_) {
    entry.key_mark = mark;
    entry.value.set_mark(mark);
  }
}

void ConfigNode::erase(std::string_view key) {
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->key == key) {
      entries_.erase(it);
      return;
    }
  }
}

const char* ConfigNode::kind_name() const noexcept {
  switch (kind_) {
    case Kind::null:
      return "nothing";
    case Kind::scalar:
      return "a single value";
    case Kind::sequence:
      return "a list";
    case Kind::map:
      return "a map";
  }
  return "?";
}

void merge_config(ConfigNode& base, const ConfigNode& overlay) {
  if (overlay.is_null()) return;
  if (!base.is_map() || !overlay.is_map()) {
    base = overlay;
    return;
  }
  for (const ConfigNode::Entry& entry : overlay.entries()) {
    auto existing = std::find_if(base.entries().begin(), base.entries().end(),
                                 [&](const ConfigNode::Entry& e) { return e.key == entry.key; });
    if (existing != base.entries().end()) {
      existing->key_mark = entry.key_mark;  // the overlay is where the key was last written
      merge_config(existing->value, entry.value);
    } else {
      base.entries().push_back(entry);
    }
  }
}

}  // namespace ohprl
