#include "engine/pipeline/pipeline.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace ohprl {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopLevelKeys = {"include",  "description", "task", "method",
                                                "operator", "resolved",    "run",  "policies",
                                                "systems",  "modes"};
const std::vector<std::string> kMethodKeys = {"description", "run", "policies", "systems", "modes"};
// an operator profile sets the operator's systems (its parameters, its corrections' source), and
// under `tasks: {TASK: {systems: ...}}` what only one task has (its expert's strategies, say)
const std::vector<std::string> kOperatorKeys = {"description", "systems", "tasks"};
const std::vector<std::string> kModeKeys = {"extends", "description", "run", "policies", "systems"};
const std::vector<std::string> kPolicyKeys = {"type", "params"};
const char* const kPolicySystem = "policy";
const std::vector<std::string> kEntryKeys = {"name",      "type",  "params", "phase",  "period",
                                             "exclusive", "after", "before", "enabled"};

void reject_unknown_keys(const ConfigNode& map, const std::string& path,
                         const std::vector<std::string>& known) {
  for (const ConfigNode::Entry& entry : map.entries()) {
    if (std::find(known.begin(), known.end(), entry.key) != known.end()) continue;
    throw ConfigError(entry.key_mark, path.empty() ? entry.key : path + "." + entry.key,
                      unknown_name_message("key", entry.key, known));
  }
}

// The name a systems entry merges under: its name, else its type (a name defaults to the type).
std::string entry_name(const ConfigNode& item) {
  if (!item.is_map()) return {};
  for (const char* key : {"name", "type"}) {
    const ConfigNode* node = item.find(key);
    if (node && node->is_scalar()) return node->scalar();
  }
  return {};
}

// Entries of `overlay` patch the same-named entries of `base` or are appended. Two entries of
// one name within `overlay` are an error (as they would be in a file without includes).
void merge_systems(ConfigNode& base, const ConfigNode& overlay) {
  const std::size_t inherited = base.items().size();
  for (std::size_t k = 0; k < overlay.items().size(); ++k) {
    const ConfigNode& item = overlay.items()[k];
    const std::string name = entry_name(item);
    for (std::size_t j = 0; j < k && !name.empty(); ++j) {
      if (entry_name(overlay.items()[j]) == name) {
        throw ConfigError(item.mark(), system_key(name),
                          "duplicate system name '" + name + "' (first defined at " +
                              overlay.items()[j].mark().to_string() + ")");
      }
    }
    auto end = base.items().begin() + static_cast<std::ptrdiff_t>(inherited);
    auto same = std::find_if(base.items().begin(), end, [&](const ConfigNode& b) {
      return !name.empty() && entry_name(b) == name;
    });
    if (same != end) {
      merge_config(*same, item);
    } else {
      base.items().push_back(item);
    }
  }
}

void merge_pipeline(ConfigNode& base, const ConfigNode& overlay);

// modes merge mode by mode, each as a pipeline (its systems by name)
void merge_modes(ConfigNode& base, const ConfigNode& overlay) {
  for (const ConfigNode::Entry& mode : overlay.entries()) {
    ConfigNode* existing = base.find(mode.key);
    if (existing != nullptr && existing->is_map() && mode.value.is_map()) {
      merge_pipeline(*existing, mode.value);
    } else {
      base.set(mode.key, mode.key_mark, mode.value);
    }
  }
}

void merge_pipeline(ConfigNode& base, const ConfigNode& overlay) {
  for (const ConfigNode::Entry& entry : overlay.entries()) {
    ConfigNode* existing = base.find(entry.key);
    if (entry.key == "systems" && existing && existing->is_sequence() &&
        entry.value.is_sequence()) {
      merge_systems(*existing, entry.value);
    } else if (entry.key == "modes" && existing && existing->is_map() && entry.value.is_map()) {
      merge_modes(*existing, entry.value);
    } else if (existing != nullptr) {
      merge_config(*existing, entry.value);
    } else {
      base.entries().push_back(entry);
    }
  }
}

ConfigNode load_tree(const ConfigNode& doc, const std::string& path,
                     std::vector<std::string>& stack, std::vector<std::string>& files);

// what include cycles compare; a path the system cannot resolve (a name too long, say) is taken
// as written, and opening it then says it cannot be used, with the include's line
std::string include_identity(const fs::path& path) {
  std::error_code unresolvable;
  const fs::path canonical = fs::weakly_canonical(path, unresolvable);
  return unresolvable ? path.lexically_normal().string() : canonical.string();
}

ConfigNode load_file_tree(const std::string& path, const SourceMark& included_at,
                          std::vector<std::string>& stack, std::vector<std::string>& files) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw ConfigError(included_at, "include", "cannot open included file '" + path + "'");
  }
  return load_tree(ConfigNode::parse_file(path), path, stack, files);
}

ConfigNode load_tree(const ConfigNode& doc, const std::string& path,
                     std::vector<std::string>& stack, std::vector<std::string>& files) {
  if (doc.is_null()) throw ConfigError({path, 1, 1}, "", "the pipeline file is empty");
  if (!doc.is_map()) {
    throw ConfigError(doc.mark(), "",
                      "a pipeline file is a map with the keys include, description, run, systems");
  }
  reject_unknown_keys(doc, "", kTopLevelKeys);
  stack.push_back(include_identity(path));

  ConfigNode merged = ConfigNode::make_map(doc.mark());
  if (const ConfigNode* include = doc.find("include")) {
    std::vector<const ConfigNode*> names;
    if (include->is_sequence()) {
      for (const ConfigNode& item : include->items()) names.push_back(&item);
    } else {
      names.push_back(include);
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string key =
          include->is_sequence() ? "include[" + std::to_string(i) + "]" : std::string("include");
      if (!names[i]->is_scalar()) param_detail::fail_kind(*names[i], key, "a file name");
      const fs::path child = fs::path(path).parent_path() / names[i]->scalar();
      const std::string canonical = include_identity(child);
      if (std::find(stack.begin(), stack.end(), canonical) != stack.end()) {
        throw ConfigError(names[i]->mark(), key,
                          "include cycle: '" + child.string() + "' is already being included");
      }
      merge_pipeline(merged, load_file_tree(child.string(), names[i]->mark(), stack, files));
    }
  }
  ConfigNode own = doc;
  own.erase("include");
  merge_pipeline(merged, own);
  stack.pop_back();
  files.push_back(path);
  return merged;
}

// Applies "a.b.c=value"; inside `systems`, a segment names an entry.
void override_tree(ConfigNode& root, const ConfigOverride& override_value) {
  const SourceMark mark{override_value.origin.empty()
                            ? "--set " + override_value.path + "=" + override_value.value
                            : override_value.origin,
                        0, 0};
  if (override_value.path == "include" || override_value.path.rfind("include.", 0) == 0) {
    throw ConfigError(mark, "include", "includes cannot be set from the command line");
  }
  ConfigNode value = ConfigNode::parse_string(override_value.value, mark.file);
  if (value.is_null()) value = ConfigNode::make_scalar("", mark);
  value.set_mark(mark);  // the command line has no lines or columns

  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = override_value.path.find('.', start);
    parts.push_back(override_value.path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  ConfigNode* at = &root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw ConfigError(mark, override_value.path, "empty segment in the key path");
    const bool last = i + 1 == parts.size();
    if (at->is_sequence()) {
      auto it = std::find_if(at->items().begin(), at->items().end(),
                             [&](const ConfigNode& item) { return entry_name(item) == part; });
      if (it == at->items().end()) {
        throw ConfigError(mark, override_value.path, "no system named '" + part + "'");
      }
      if (last) throw ConfigError(mark, override_value.path, "cannot replace a whole system entry");
      at = &*it;
      continue;
    }
    if (at->is_null()) *at = ConfigNode::make_map(mark);
    if (!at->is_map()) {
      throw ConfigError(
          mark, override_value.path,
          "'" + part + "' cannot be set: what holds it is " + at->kind_name() + ", not a map");
    }
    if (last) {
      at->set(part, mark, value);
    } else {
      if (at->find(part) == nullptr) at->set(part, mark, ConfigNode::make_map(mark));
      at = at->find(part);
    }
  }
}

template <class T>
T read_field(const ConfigNode& node, const std::string& key, const Spec& spec) {
  T value{};
  ParamReader::read(node, key, value, spec);
  return value;
}

std::vector<std::string> mode_names_of(const ConfigNode& tree) {
  std::vector<std::string> names;
  const ConfigNode* modes = tree.find("modes");
  if (modes != nullptr && modes->is_map()) {
    for (const ConfigNode::Entry& e : modes->entries()) names.push_back(e.key);
  }
  return names;
}

// The patch of mode `name`: the modes it extends first, then its own keys.
ConfigNode mode_patch(const ConfigNode& tree, const std::string& name, const SourceMark& asked_at,
                      std::vector<std::string>& stack) {
  const ConfigNode* modes = tree.find("modes");
  const ConfigNode* mode = modes != nullptr && modes->is_map() ? modes->find(name) : nullptr;
  if (mode == nullptr) {
    const std::vector<std::string> known = mode_names_of(tree);
    throw ConfigError(modes != nullptr ? modes->mark() : asked_at, "modes",
                      known.empty() ? "the pipeline declares no modes, so it has no '" + name +
                                          "' mode (see pipelines/base/arm.yaml)"
                                    : unknown_name_message("mode", name, known));
  }
  const std::string key = "modes." + name;
  if (std::find(stack.begin(), stack.end(), name) != stack.end()) {
    throw ConfigError(mode->mark(), key, "mode '" + name + "' extends itself");
  }
  if (!mode->is_map()) param_detail::fail_kind(*mode, key, "a map of pipeline keys");
  reject_unknown_keys(*mode, key, kModeKeys);
  stack.push_back(name);
  ConfigNode patch = ConfigNode::make_map(mode->mark());
  if (const ConfigNode* extends = mode->find("extends")) {
    std::vector<const ConfigNode*> names;
    if (extends->is_sequence()) {
      for (const ConfigNode& item : extends->items()) names.push_back(&item);
    } else {
      names.push_back(extends);
    }
    for (const ConfigNode* n : names) {
      if (!n->is_scalar()) param_detail::fail_kind(*n, key + ".extends", "a mode name");
      merge_pipeline(patch, mode_patch(tree, n->scalar(), n->mark(), stack));
    }
  }
  ConfigNode own = *mode;
  own.erase("extends");
  merge_pipeline(patch, own);
  stack.pop_back();
  return patch;
}

// Merges the overlay the tree's `key: NAME` names (directory/NAME.yaml, one of `known`) over
// the tree; returns the name, or "" without one. The overlay keeps being named in the tree, and
// merging it again changes nothing, so a resolved pipeline loads as it was.
std::string apply_overlay(ConfigNode& tree, const std::string& key, const std::string& directory,
                          const std::vector<std::pair<std::string, std::string>>& known,
                          const std::vector<std::string>& keys, const std::string& recorded,
                          std::vector<std::string>& files) {
  const ConfigNode* node = tree.find(key);
  if (node == nullptr || node->is_null()) return "";
  const std::string name = read_field<std::string>(*node, key, Spec());
  // a run's resolved pipeline holds its overlays already, and the --set lines that came after
  // them: merging again would undo those lines (a resumed run would lose them); naming another
  // overlay over it would record that name with the first one's settings
  if (const ConfigNode* resolved = tree.find("resolved");
      resolved != nullptr && read_field<bool>(*resolved, "resolved", Spec())) {
    if (!recorded.empty() && recorded != name) {
      throw ConfigError(node->mark(), key,
                        "'" + name + "' over a run's resolved pipeline, which has " + key + " '" +
                            recorded + "' merged in it: train a new run for another " + key);
    }
    return name;
  }
  std::vector<std::string> names;
  for (const auto& [n, description] : known) names.push_back(n);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    const std::string where = directory.empty() ? "no " + key + "s directory" : directory;
    throw ConfigError(node->mark(), key,
                      unknown_name_message(key.c_str(), name, names) + " (in " + where + ")");
  }
  const std::string file = directory + "/" + name + ".yaml";
  std::vector<std::string> stack;
  std::error_code error;
  if (!fs::is_regular_file(file, error)) {
    throw ConfigError(node->mark(), key, "cannot open '" + file + "'");
  }
  ConfigNode doc = ConfigNode::parse_file(file);
  // a profile's per-task sections are not a pipeline's keys: taken out before it loads as one
  std::optional<ConfigNode> tasks;
  if (std::find(keys.begin(), keys.end(), "tasks") != keys.end() && doc.is_map()) {
    if (const ConfigNode* t = doc.find("tasks")) {
      tasks = *t;
      doc.erase("tasks");
    }
  }
  ConfigNode overlay = load_tree(doc, file, stack, files);
  reject_unknown_keys(overlay, key + " " + name, keys);
  overlay.erase("description");
  // a section for the tree's task, merged after the overlay's own systems; the others ignored
  std::optional<ConfigNode> for_this_task;
  if (const ConfigNode* per_task = tasks ? &*tasks : nullptr) {
    if (!per_task->is_map()) {
      throw ConfigError(per_task->mark(), key + " " + name + ".tasks",
                        "a map of task names, each with its own `systems:`");
    }
    const ConfigNode* task = tree.find("task");
    const std::string this_task = task != nullptr && task->is_scalar() ? task->scalar() : "";
    for (const ConfigNode::Entry& entry : per_task->entries()) {
      reject_unknown_keys(entry.value, key + " " + name + ".tasks." + entry.key, {"systems"});
      if (entry.key == this_task) for_this_task = entry.value;
    }
  }
  merge_pipeline(tree, overlay);
  if (for_this_task) merge_pipeline(tree, *for_this_task);
  return name;
}

// Applies mode `name` (when not empty) to the merged tree; the modes stay in it.
void apply_mode(ConfigNode& tree, const std::string& name, const std::string& source) {
  if (name.empty()) return;
  std::vector<std::string> stack;
  ConfigNode patch = mode_patch(tree, name, {source, 1, 1}, stack);
  patch.erase("description");
  merge_pipeline(tree, patch);
}

std::vector<OrderConstraint> read_order(const ConfigNode* node, const std::string& key) {
  std::vector<OrderConstraint> out;
  if (node == nullptr) return out;
  if (node->is_scalar()) {
    out.push_back({node->scalar(), node->mark()});
    return out;
  }
  if (!node->is_sequence()) param_detail::fail_kind(*node, key, "a system name or a list of them");
  for (std::size_t i = 0; i < node->items().size(); ++i) {
    const ConfigNode& item = node->items()[i];
    out.push_back(
        {read_field<std::string>(item, key + "[" + std::to_string(i) + "]", Spec()), item.mark()});
  }
  return out;
}

struct LoadedEntry {
  SystemEntry entry;
  Pipeline::DeclaredSystem declared;
  SourceMark type_mark;
};

LoadedEntry load_entry(const ConfigNode& item, std::size_t index, const SystemRegistry& registry,
                       const std::vector<std::string>& known_systems = {}) {
  const std::string position =
      "systems[" + std::to_string(index) + "]";  // before the name is known
  if (!item.is_map()) {
    param_detail::fail_kind(item, "systems", "a map with at least a 'type' (a system entry)");
  }
  const ConfigNode* type_node = item.find("type");
  const ConfigNode* name_node = item.find("name");
  std::string name =
      name_node ? read_field<std::string>(*name_node, position + ".name", Spec()) : "";
  if (type_node == nullptr) {
    std::string why = "missing required key 'type' (the registered system type)";
    if (!name.empty() && !known_systems.empty()) {
      // most often a misspelt name: an entry meant to change a system of an included file
      why += ": no included file has a system '" + name +
             "' for this entry to change, so it adds one (" +
             unknown_name_message("system", name, known_systems) + ")";
    }
    throw ConfigError(item.mark(), name.empty() ? position : system_key(name), why);
  }
  const std::string type = read_field<std::string>(*type_node, position + ".type", Spec());
  if (name.empty()) name = type;
  const std::string path = system_key(name);
  reject_unknown_keys(item, path, kEntryKeys);

  const SystemTypeInfo* info = registry.find(type);
  if (info == nullptr) {
    throw ConfigError(type_node->mark(), path + ".type",
                      unknown_name_message("system type", type, registry.types()));
  }

  const ConfigNode* params = item.find("params");
  if (params && params->is_null()) params = nullptr;
  ParamReader reader(params, path + ".params", params ? params->mark() : item.mark());
  BuiltSystem built;
  try {
    built = info->make(reader);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(params ? params->mark() : item.mark(), path + ".params", e.what());
  }

  LoadedEntry out;
  SystemEntry& entry = out.entry;
  entry.name = name;
  entry.type = type;
  entry.system = built.system;
  entry.mark = item.mark();
  built.system->declare(entry.declaration);
  if (const ConfigNode* phase = item.find("phase")) {
    const auto text =
        read_field<std::string>(*phase, path + ".phase", Spec().one_of(phase_names()));
    entry.declaration.phase = *phase_from_string(text);
  }
  if (const ConfigNode* period = item.find("period")) {
    entry.declaration.period = read_field<std::uint32_t>(*period, path + ".period", Spec().min(1));
  }
  if (const ConfigNode* exclusive = item.find("exclusive")) {
    entry.declaration.exclusive = read_field<bool>(*exclusive, path + ".exclusive", Spec());
  }
  entry.after = read_order(item.find("after"), path + ".after");
  entry.before = read_order(item.find("before"), path + ".before");
  out.declared = {name, built.params};
  out.type_mark = type_node->mark();
  return out;
}

void check_every_read_component_is_written(const std::vector<LoadedEntry>& loaded) {
  std::vector<DataId> written;
  for (const LoadedEntry& l : loaded) {
    for (DataId id : l.entry.declaration.writes) written.push_back(id);
    for (DataId id : l.entry.declaration.creates) written.push_back(id);
  }
  std::sort(written.begin(), written.end());
  const DataRegistry& data = DataRegistry::instance();
  for (const LoadedEntry& l : loaded) {
    for (DataId id : l.entry.declaration.reads) {
      const DataInfo& info = data.info(id);
      if (info.kind != DataKind::component) continue;  // resources may come from set-up
      if (std::binary_search(written.begin(), written.end(), id)) continue;
      throw ConfigError(l.type_mark, system_key(l.entry.name),
                        "reads component '" + info.name +
                            "', which no system in this pipeline writes; add a system that "
                            "writes it or remove '" +
                            l.entry.name + "'");
    }
  }
}

// Validates every entry of `policies` and loads the chosen one as the system named `policy`.
void load_policies(const ConfigNode& tree, const ConfigNode* run, const SystemRegistry& registry,
                   Pipeline& pipeline, std::vector<LoadedEntry>& loaded) {
  const ConfigNode* policies = tree.find("policies");
  const ConfigNode* chosen_node = run ? run->find("policy") : nullptr;
  if (policies == nullptr || policies->is_null()) {
    if (!pipeline.run.policy.empty()) {
      throw ConfigError(chosen_node ? chosen_node->mark() : tree.mark(), "run.policy",
                        "names a policy, but the pipeline has no 'policies' section");
    }
    return;
  }
  if (!policies->is_map() || policies->entries().empty()) {
    param_detail::fail_kind(*policies, "policies", "a map of named policies");
  }
  std::vector<std::string> names;
  for (const ConfigNode::Entry& entry : policies->entries()) names.push_back(entry.key);
  if (pipeline.run.policy.empty()) pipeline.run.policy = names.front();
  if (std::find(names.begin(), names.end(), pipeline.run.policy) == names.end()) {
    throw ConfigError(chosen_node ? chosen_node->mark() : tree.mark(), "run.policy",
                      unknown_name_message("policy", pipeline.run.policy, names));
  }
  for (std::size_t i = 0; i < policies->entries().size(); ++i) {
    const ConfigNode::Entry& entry = policies->entries()[i];
    const std::string key = "policies." + entry.key;
    if (!entry.value.is_map()) param_detail::fail_kind(entry.value, key, "a map with a type");
    reject_unknown_keys(entry.value, key, kPolicyKeys);
    ConfigNode as_system = entry.value;
    as_system.set("name", entry.key_mark, ConfigNode::make_scalar(kPolicySystem, entry.key_mark));
    LoadedEntry l;
    try {
      l = load_entry(as_system, i, registry);
    } catch (const ConfigError& e) {
      // name the policy, not the system it would become
      std::string inner = e.key();
      const std::string prefix = system_key(kPolicySystem);
      if (inner.rfind(prefix, 0) == 0) inner = key + inner.substr(prefix.size());
      throw ConfigError(e.mark(), inner, e.message());
    }
    pipeline.policies.push_back({entry.key, l.entry.type, l.declared.params});
    if (entry.key == pipeline.run.policy) loaded.push_back(std::move(l));
  }
}

Pipeline build(ConfigNode tree, const std::string& source, std::vector<std::string> files,
               const SystemRegistry& registry, const std::vector<ConfigOverride>& overrides,
               const std::string& mode) {
  reject_unknown_keys(tree, "", kTopLevelKeys);
  // the method and the operator profile first (--method and --operator are overrides of
  // `method` and `operator`), then the mode, then the overrides
  const auto written = [&tree](const char* key) {
    const ConfigNode* n = tree.find(key);
    return n != nullptr && n->is_scalar() ? n->scalar() : std::string();
  };
  const std::string written_method = written("method"), written_operator = written("operator");
  for (const ConfigOverride& o : overrides) {
    if (o.path == "method" || o.path == "operator") override_tree(tree, o);
  }
  const std::string method = apply_overlay(tree, "method", registry.methods_directory(),
                                           registry.methods(), kMethodKeys, written_method, files);
  const std::string operator_profile =
      apply_overlay(tree, "operator", registry.operators_directory(), registry.operators(),
                    kOperatorKeys, written_operator, files);
  apply_mode(tree, mode, source);
  for (const ConfigOverride& o : overrides) override_tree(tree, o);
  reject_unknown_keys(tree, "", kTopLevelKeys);

  Pipeline pipeline;
  pipeline.source = source;
  pipeline.files = std::move(files);
  pipeline.method = method;
  pipeline.operator_profile = operator_profile;
  pipeline.mode = mode;
  pipeline.mode_names = mode_names_of(tree);
  if (const ConfigNode* modes = tree.find("modes")) {
    if (!modes->is_map() && !modes->is_null()) {
      param_detail::fail_kind(*modes, "modes", "a map of named modes");
    }
    pipeline.modes = *modes;
  }
  if (const ConfigNode* description = tree.find("description")) {
    pipeline.description = read_field<std::string>(*description, "description", Spec());
  }
  if (const ConfigNode* task = tree.find("task")) {
    std::vector<std::string> known;
    for (const auto& [name, doc] : registry.tasks()) known.push_back(name);
    pipeline.task = read_field<std::string>(*task, "task", Spec());
    if (std::find(known.begin(), known.end(), pipeline.task) == known.end()) {
      throw ConfigError(task->mark(), "task", unknown_name_message("task", pipeline.task, known));
    }
  }
  const ConfigNode* run = tree.find("run");
  if (run && run->is_null()) run = nullptr;
  ParamReader run_reader(run, "run", tree.mark());
  pipeline.run.visit(run_reader);
  run_reader.finish();
  if (pipeline.run.workers > 1 && pipeline.run.executor_kind() == ExecutorKind::serial) {
    const ConfigNode* workers = run ? run->find("workers") : nullptr;
    throw ConfigError(workers ? workers->mark() : tree.mark(), "run.workers",
                      std::to_string(pipeline.run.workers) +
                          " workers need 'executor: tbb'; the serial executor uses one");
  }

  const ConfigNode* systems = tree.find("systems");
  if (systems == nullptr) {
    throw ConfigError({source, 1, 1}, "systems", "missing required key 'systems'");
  }
  if (!systems->is_sequence()) param_detail::fail_kind(*systems, "systems", "a list of systems");

  std::vector<LoadedEntry> loaded;
  load_policies(tree, run, registry, pipeline, loaded);
  std::vector<std::string> typed_names;  // for a message about an entry without a type
  for (const ConfigNode& item : systems->items()) {
    if (item.is_map() && item.find("type") != nullptr) typed_names.push_back(entry_name(item));
  }
  for (std::size_t index = 0; index < systems->items().size(); ++index) {
    const ConfigNode& item = systems->items()[index];
    if (item.is_map()) {
      if (const ConfigNode* enabled = item.find("enabled")) {
        const std::string name = entry_name(item);
        if (!read_field<bool>(*enabled, system_key(name) + ".enabled", Spec())) continue;
      }
    }
    loaded.push_back(load_entry(item, index, registry, typed_names));
  }
  if (loaded.empty()) throw ConfigError(systems->mark(), "systems", "the pipeline has no systems");
  check_every_read_component_is_written(loaded);

  std::vector<SystemEntry> entries;
  for (LoadedEntry& l : loaded) {
    pipeline.declared.push_back(l.declared);
    entries.push_back(std::move(l.entry));
  }
  pipeline.schedule = std::make_unique<Schedule>(std::move(entries));
  return pipeline;
}

void emit_config(YAML::Emitter& out, const ConfigNode& node) {
  switch (node.kind()) {
    case ConfigNode::Kind::null:
      out << YAML::Null;
      break;
    case ConfigNode::Kind::scalar:
      if (node.quoted()) {
        out << YAML::DoubleQuoted << node.scalar();
      } else {
        out << node.scalar();
      }
      break;
    case ConfigNode::Kind::sequence:
      out << YAML::BeginSeq;
      for (const ConfigNode& item : node.items()) emit_config(out, item);
      out << YAML::EndSeq;
      break;
    case ConfigNode::Kind::map:
      out << YAML::BeginMap;
      for (const ConfigNode::Entry& e : node.entries()) {
        out << YAML::Key << e.key << YAML::Value;
        emit_config(out, e.value);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

void apply_override(ConfigNode& root, const ConfigOverride& override_value) {
  override_tree(root, override_value);
}

ExecutorKind RunSettings::executor_kind() const {
  return executor == "tbb" ? ExecutorKind::tbb : ExecutorKind::serial;
}

Pipeline load_pipeline(const std::string& path, const SystemRegistry& registry,
                       const std::vector<ConfigOverride>& overrides, const std::string& mode) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw ConfigError({path, 0, 0}, "", "cannot open the pipeline file");
  }
  std::vector<std::string> stack, files;
  ConfigNode tree = load_tree(ConfigNode::parse_file(path), path, stack, files);
  return build(std::move(tree), path, std::move(files), registry, overrides, mode);
}

Pipeline load_pipeline_text(const std::string& text, const std::string& source_name,
                            const SystemRegistry& registry,
                            const std::vector<ConfigOverride>& overrides, const std::string& mode) {
  std::vector<std::string> stack, files;
  ConfigNode tree =
      load_tree(ConfigNode::parse_string(text, source_name), source_name, stack, files);
  return build(std::move(tree), source_name, std::move(files), registry, overrides, mode);
}

ConfigOverride parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError({"--set " + text, 0, 0}, "", "expected KEY.PATH=VALUE");
  }
  return {text.substr(0, eq), text.substr(eq + 1), "--set " + text};
}

std::string resolved_pipeline_yaml(const Pipeline& pipeline) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  if (!pipeline.description.empty()) {
    out << YAML::Key << "description" << YAML::Value << pipeline.description;
  }
  if (!pipeline.task.empty()) out << YAML::Key << "task" << YAML::Value << pipeline.task;
  if (!pipeline.method.empty()) out << YAML::Key << "method" << YAML::Value << pipeline.method;
  if (!pipeline.operator_profile.empty()) {
    out << YAML::Key << "operator" << YAML::Value << pipeline.operator_profile;
  }
  // the overlays above are merged below already: named, not merged again when this is loaded
  out << YAML::Key << "resolved" << YAML::Value << true;
  out << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  RunSettings run = pipeline.run;
  ParamWriter run_writer(out);
  run.visit(run_writer);
  out << YAML::EndMap;

  if (!pipeline.policies.empty()) {
    out << YAML::Key << "policies" << YAML::Value << YAML::BeginMap;
    for (const Pipeline::PolicyChoice& p : pipeline.policies) {
      out << YAML::Key << p.name << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "type" << YAML::Value << p.type;
      if (!p.params->empty()) {
        out << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
        p.params->write(out);
        out << YAML::EndMap;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }

  out << YAML::Key << "systems" << YAML::Value << YAML::BeginSeq;
  const Schedule& schedule = *pipeline.schedule;
  for (const Pipeline::DeclaredSystem& declared : pipeline.declared) {
    if (!pipeline.policies.empty() && declared.name == kPolicySystem) continue;  // from policies
    const SystemEntry& entry = schedule.entry(schedule.find(declared.name));
    const Declaration& d = entry.declaration;
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << entry.name;
    out << YAML::Key << "type" << YAML::Value << entry.type;
    out << YAML::Key << "phase" << YAML::Value << to_string(d.phase);
    out << YAML::Key << "period" << YAML::Value << d.period;
    out << YAML::Key << "exclusive" << YAML::Value << (d.exclusive ? "true" : "false");
    for (const auto& [key, list] : {std::pair{"after", &entry.after}, {"before", &entry.before}}) {
      if (list->empty()) continue;
      out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const OrderConstraint& c : *list) out << c.other;
      out << YAML::EndSeq;
    }
    if (!declared.params->empty()) {
      out << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
      declared.params->write(out);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (pipeline.modes.is_map() && !pipeline.modes.entries().empty()) {
    // as written (they patch this file's systems by name): `ohprl eval` applies `evaluate`
    out << YAML::Key << "modes" << YAML::Value;
    emit_config(out, pipeline.modes);
  }
  out << YAML::EndMap;

  std::string header = "# Resolved by ohprl from " + pipeline.source;
  if (pipeline.files.size() > 1) {
    header += " (with ";
    for (std::size_t i = 0; i + 1 < pipeline.files.size(); ++i) {
      header += (i ? ", " : "") + pipeline.files[i];
    }
    header += ")";
  }
  header += ".\n";
  if (!pipeline.mode.empty()) header += "# Mode '" + pipeline.mode + "' is applied.\n";
  header += "# Every parameter is written out; running this file alone repeats the run.\n";
  return header + out.c_str() + "\n";
}

}  // namespace ohprl
