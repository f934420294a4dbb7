#include "sessions/experiment.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "engine/pipeline/config_node.h"
#include "systems/register_builtin.h"

namespace ohprl::sessions {
namespace {

namespace fs = std::filesystem;

// the mark of item i of list `key`, or of the file's root
SourceMark item_mark(const ConfigNode& root, const char* key, std::size_t i) {
  const ConfigNode* list = root.find(key);
  if (list != nullptr && list->is_sequence() && i < list->items().size()) {
    return list->items()[i].mark();
  }
  return root.mark();
}

template <class T>
void refuse_repeats(const ConfigNode& root, const char* key, const std::vector<T>& values) {
  std::set<T> seen;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!seen.insert(values[i]).second) {
      throw ConfigError(item_mark(root, key, i), std::string(key) + "[" + std::to_string(i) + "]",
                        "listed twice");
    }
  }
  if (values.empty()) throw ConfigError(root.mark(), key, "lists nothing");
}

// the --set lines of `key`[i].set, each naming where it was written
void append_lines(const ConfigNode& root, const char* key, std::size_t i,
                  const std::vector<std::string>& set, std::vector<ConfigOverride>& lines) {
  const SourceMark at = item_mark(root, key, i);
  for (const std::string& text : set) {
    ConfigOverride line = parse_override(text);
    line.origin = at.to_string() + " (" + key + "[" + std::to_string(i) + "].set: " + text + ")";
    lines.push_back(line);
  }
}

// pipelines/ beside the methods' directory
std::string task_pipeline(const std::string& task) {
  return (fs::path(builtin_registry().methods_directory()).parent_path() / (task + ".yaml"))
      .string();
}

}  // namespace

Experiment load_experiment(const std::string& path, const std::vector<ConfigOverride>& overrides) {
  if (!fs::exists(path)) throw UsageError("no experiment file '" + path + "'");
  ConfigNode root = ConfigNode::parse_file(path);
  if (!root.is_map()) throw ConfigError(root.mark(), "", "an experiment file is a map");
  for (const ConfigOverride& o : overrides) apply_override(root, o);
  Experiment experiment;
  experiment.file = path;
  ParamReader reader(&root, "", root.mark());
  experiment.spec.visit(reader);
  reader.finish();
  const ExperimentSpec& spec = experiment.spec;
  refuse_repeats(root, "tasks", spec.tasks);
  refuse_repeats(root, "methods", spec.methods);
  refuse_repeats(root, "seeds", spec.seeds);
  if (!spec.operators.empty()) refuse_repeats(root, "operators", spec.operators);  // [] is none
  std::vector<std::string> known_operators;
  for (const auto& [name, description] : builtin_registry().operators()) {
    known_operators.push_back(name);
  }
  for (std::size_t i = 0; i < spec.operators.size(); ++i) {
    if (std::find(known_operators.begin(), known_operators.end(), spec.operators[i]) ==
        known_operators.end()) {
      throw ConfigError(
          item_mark(root, "operators", i), "operators[" + std::to_string(i) + "]",
          unknown_name_message("operator profile", spec.operators[i], known_operators));
    }
  }

  std::vector<std::string> known_methods;
  for (const auto& [name, description] : builtin_registry().methods()) {
    known_methods.push_back(name);
  }
  for (std::size_t i = 0; i < spec.tasks.size(); ++i) {
    if (!fs::exists(task_pipeline(spec.tasks[i]))) {
      throw ConfigError(item_mark(root, "tasks", i), "tasks[" + std::to_string(i) + "]",
                        "no training pipeline " + task_pipeline(spec.tasks[i]));
    }
  }
  for (std::size_t i = 0; i < spec.methods.size(); ++i) {
    if (std::find(known_methods.begin(), known_methods.end(), spec.methods[i]) ==
        known_methods.end()) {
      throw ConfigError(item_mark(root, "methods", i), "methods[" + std::to_string(i) + "]",
                        unknown_name_message("method", spec.methods[i], known_methods));
    }
  }
  std::vector<std::string> variant_names;
  for (std::size_t i = 0; i < spec.variants.size(); ++i) {
    const std::string& name = spec.variants[i].name;
    const std::string key = "variants[" + std::to_string(i) + "].name";
    // it goes into directory names, cell ids, results.csv's columns and slurm/cells.txt's lines
    if (name.empty() ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                               "0123456789_.-") != std::string::npos) {
      throw ConfigError(item_mark(root, "variants", i), key,
                        "'" + name + "': a variant's name is letters, digits, '_', '.' and '-'");
    }
    if (std::find(variant_names.begin(), variant_names.end(), name) != variant_names.end()) {
      throw ConfigError(item_mark(root, "variants", i), key, "'" + name + "' is listed twice");
    }
    variant_names.push_back(name);
    for (std::size_t k = 0; k < spec.variants[i].methods.size(); ++k) {
      const std::string& m = spec.variants[i].methods[k];
      if (std::find(spec.methods.begin(), spec.methods.end(), m) == spec.methods.end()) {
        throw ConfigError(item_mark(root, "variants", i),
                          "variants[" + std::to_string(i) + "].methods[" + std::to_string(k) + "]",
                          unknown_name_message("method of this experiment", m, spec.methods));
      }
    }
  }
  // every method runs under at least one variant, so that none is dropped without a word
  for (std::size_t i = 0; i < spec.methods.size() && !spec.variants.empty(); ++i) {
    const bool covered =
        std::any_of(spec.variants.begin(), spec.variants.end(), [&](const ExperimentVariant& v) {
          return v.methods.empty() ||
                 std::find(v.methods.begin(), v.methods.end(), spec.methods[i]) != v.methods.end();
        });
    if (!covered) {
      throw ConfigError(
          item_mark(root, "methods", i), "methods[" + std::to_string(i) + "]",
          "'" + spec.methods[i] + "' is in no variant: every variant's `methods` leaves it out");
    }
  }
  for (std::size_t i = 0; i < spec.overrides.size(); ++i) {
    const ExperimentOverride& o = spec.overrides[i];
    const std::string key = "overrides[" + std::to_string(i) + "]";
    const auto& tasks = spec.tasks;
    const auto& methods = spec.methods;
    if (!o.task.empty() && std::find(tasks.begin(), tasks.end(), o.task) == tasks.end()) {
      throw ConfigError(item_mark(root, "overrides", i), key + ".task",
                        unknown_name_message("task", o.task, tasks));
    }
    if (!o.method.empty() && std::find(methods.begin(), methods.end(), o.method) == methods.end()) {
      throw ConfigError(item_mark(root, "overrides", i), key + ".method",
                        unknown_name_message("method", o.method, methods));
    }
    if (!o.variant.empty() &&
        std::find(variant_names.begin(), variant_names.end(), o.variant) == variant_names.end()) {
      throw ConfigError(item_mark(root, "overrides", i), key + ".variant",
                        unknown_name_message("variant", o.variant, variant_names));
    }
  }

  // the arms: each method, or each method once per variant
  std::vector<const ExperimentVariant*> variants;
  for (const ExperimentVariant& v : spec.variants) variants.push_back(&v);
  if (variants.empty()) variants.push_back(nullptr);
  std::vector<std::string> profiles = spec.operators;
  if (profiles.empty()) profiles.push_back("");
  for (const std::string& method : spec.methods) {
    for (const ExperimentVariant* v : variants) {
      if (v != nullptr && !v->methods.empty() &&
          std::find(v->methods.begin(), v->methods.end(), method) == v->methods.end()) {
        continue;  // a variant of another method's setting
      }
      for (const std::string& profile : profiles) {
        ExperimentArm arm;
        arm.method = method;
        arm.variant = v != nullptr ? v->name : "";
        arm.operator_profile = profile;
        arm.label = (v != nullptr ? method + "+" + v->name : method) +
                    (profile.empty() ? "" : "@" + profile);
        experiment.arms.push_back(arm);
      }
    }
  }

  for (const std::string& task : spec.tasks) {
    for (const ExperimentArm& arm : experiment.arms) {
      std::vector<ConfigOverride> lines;
      if (!arm.operator_profile.empty()) {  // loaded before any line, as --operator is
        lines.push_back(
            {"operator", arm.operator_profile, path + ": operator " + arm.operator_profile});
      }
      for (std::size_t i = 0; i < spec.variants.size(); ++i) {
        if (spec.variants[i].name != arm.variant) continue;
        append_lines(root, "variants", i, spec.variants[i].set, lines);
      }
      for (std::size_t i = 0; i < spec.overrides.size(); ++i) {
        const ExperimentOverride& o = spec.overrides[i];
        if ((!o.task.empty() && o.task != task) || (!o.method.empty() && o.method != arm.method) ||
            (!o.variant.empty() && o.variant != arm.variant)) {
          continue;
        }
        append_lines(root, "overrides", i, o.set, lines);
      }
      // what the cell's training runs with, loaded now so that a mistake shows before any run
      std::vector<ConfigOverride> check = lines;
      check.push_back({"method", arm.method, path + ": method " + arm.method});
      check.push_back({"run.ticks", std::to_string(spec.steps), path + ": steps"});
      (void)load_pipeline(task_pipeline(task), builtin_registry(), check);
      for (const std::int64_t seed : spec.seeds) {
        ExperimentCell cell;
        cell.task = task;
        cell.method = arm.method;
        cell.variant = arm.variant;
        cell.operator_profile = arm.operator_profile;
        cell.arm = arm.label;
        cell.seed = seed;
        cell.id = task + "/" + arm.label + "/seed-" + std::to_string(seed);
        cell.pipeline = task_pipeline(task);
        cell.overrides = lines;
        experiment.cells.push_back(std::move(cell));
      }
    }
  }
  return experiment;
}

std::string resolved_experiment_yaml(const Experiment& experiment) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  ParamWriter writer(out);
  ExperimentSpec spec = experiment.spec;
  spec.visit(writer);
  out << YAML::EndMap;
  return "# resolved from " + experiment.file + "\n" + out.c_str() + "\n";
}

const ExperimentCell& find_cell(const Experiment& experiment, const std::string& id) {
  std::vector<std::string> ids;
  for (const ExperimentCell& c : experiment.cells) {
    if (c.id == id) return c;
    ids.push_back(c.id);
  }
  throw UsageError(unknown_name_message("cell", id, ids));
}

}  // namespace ohprl::sessions
