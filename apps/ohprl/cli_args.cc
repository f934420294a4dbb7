#include "apps/ohprl/cli_args.h"

#include <algorithm>

#include "engine/pipeline/scalar_format.h"

namespace ohprl::cli {

std::string CommandSpec::usage() const {
  std::string out = "usage: ohprl " + name;
  for (const std::string& p : positionals) out += " " + p;
  for (const std::string& p : optional_positionals) out += " [" + p + "]";
  for (const FlagSpec& f : flags) {
    out += " [--" + f.name + (f.value_name.empty() ? "" : " " + f.value_name) + "]";
    if (f.repeatable) out += "...";
  }
  return out;
}

std::string CommandSpec::help() const {
  std::string out = usage() + "\n\n" + summary + "\n";
  if (!flags.empty()) {
    out += "\noptions:\n";
    for (const FlagSpec& f : flags) {
      std::string left = "  --" + f.name + (f.value_name.empty() ? "" : " " + f.value_name);
      if (left.size() < 24) left.resize(24, ' ');
      out += left + " " + f.help + "\n";
    }
    out += "  --help                 this text\n";
  }
  if (!details.empty()) out += "\n" + details + "\n";
  return out;
}

Args::Args(const CommandSpec& spec, const std::vector<std::string>& argv) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help_ = true;
      return;
    }
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positionals_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2), value;
    const std::size_t eq = name.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    auto flag = std::find_if(spec.flags.begin(), spec.flags.end(),
                             [&](const FlagSpec& f) { return f.name == name; });
    if (flag == spec.flags.end()) {
      throw UsageError("ohprl " + spec.name + ": unknown option --" + name + "\n" + spec.usage());
    }
    if (flag->value_name.empty()) {
      if (inline_value) throw UsageError("ohprl " + spec.name + ": --" + name + " takes no value");
    } else if (!inline_value) {
      if (i + 1 >= argv.size()) {
        throw UsageError("ohprl " + spec.name + ": --" + name + " needs a value (" +
                         flag->value_name + ")");
      }
      value = argv[++i];
    }
    if (!flag->repeatable && has(name)) {
      throw UsageError("ohprl " + spec.name + ": --" + name + " given twice");
    }
    flags_.emplace_back(name, value);
  }
  if (positionals_.size() < spec.positionals.size()) {
    throw UsageError("ohprl " + spec.name + ": missing " + spec.positionals[positionals_.size()] +
                     "\n" + spec.usage());
  }
  if (positionals_.size() > spec.positionals.size() + spec.optional_positionals.size()) {
    throw UsageError("ohprl " + spec.name + ": unexpected argument '" + positionals_.back() +
                     "'\n" + spec.usage());
  }
}

bool Args::has(const std::string& flag) const {
  return std::any_of(flags_.begin(), flags_.end(), [&](const auto& f) { return f.first == flag; });
}

std::optional<std::string> Args::value(const std::string& flag) const {
  for (const auto& [name, value] : flags_) {
    if (name == flag) return value;
  }
  return std::nullopt;
}

std::vector<std::string> Args::values(const std::string& flag) const {
  std::vector<std::string> out;
  for (const auto& [name, value] : flags_) {
    if (name == flag) out.push_back(value);
  }
  return out;
}

std::optional<double> Args::number(const std::string& flag, double lo, double hi) const {
  const auto text = value(flag);
  if (!text) return std::nullopt;
  const auto parsed = parse_double(*text);
  if (!parsed || !(*parsed >= lo && *parsed <= hi)) {
    throw UsageError("--" + flag + " expects a number in [" + format_double(lo) + ", " +
                     format_double(hi) + "], got '" + *text + "'");
  }
  return parsed;
}

std::optional<std::vector<std::int64_t>> Args::integers(const std::string& flag, std::int64_t lo,
                                                        std::int64_t hi) const {
  const auto text = value(flag);
  if (!text) return std::nullopt;
  std::vector<std::int64_t> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text->find(',', start);
    const auto n = parse_int64(text->substr(start, comma - start));
    if (!n || *n < lo || *n > hi) {
      throw UsageError("--" + flag + " expects integers in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "] separated by commas, got '" + *text + "'");
    }
    out.push_back(*n);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::optional<long long> Args::integer(const std::string& flag, long long lo) const {
  const auto text = value(flag);
  if (!text) return std::nullopt;
  const auto parsed = parse_int64(*text);
  if (!parsed || *parsed < lo) {
    throw UsageError("--" + flag + " expects an integer >= " + std::to_string(lo) + ", got '" +
                     *text + "'");
  }
  return *parsed;
}

}  // namespace ohprl::cli
