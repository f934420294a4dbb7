#include "apps/ohprl/commands.h"

#include <algorithm>
#include <iostream>

#include "engine/core/errors.h"
#include "engine/nn/gemm_backend.h"

namespace ohprl::cli {
namespace {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
      validate_command(),   profile_command(),        run_command(),
      demos_command(),      train_command(),          eval_command(),
      beta_field_command(), record_rewards_command(), reward_classifier_command(),
      systems_command(),    methods_command(),        operators_command(),
      experiment_command(), encoder_command(),        keys_command()};
  return commands;
}

std::string overview() {
  std::string out =
      "ohprl " OHPRL_VERSION
      " - human-in-the-loop reinforcement learning for robot manipulation\n"
      "\nusage: ohprl COMMAND [ARGS]   (ohprl COMMAND --help for details)\n\ncommands:\n";
  // the summaries line up after the longest name, with two spaces at least
  std::size_t width = std::string("help [COMMAND]").size();
  for (const Command& c : all_commands()) width = std::max(width, c.spec.name.size());
  const auto line = [&](std::string name, const std::string& summary) {
    name.resize(width + 2, ' ');
    out += "  " + name + summary + "\n";
  };
  line("help [COMMAND]", "this overview, or a command's help");
  for (const Command& c : all_commands()) line(c.spec.name, c.spec.summary);
  out +=
      "\nexit codes: 0 ok, 1 run-time failure, 2 usage or configuration error,\n"
      "            130 stopped by Ctrl-C or SIGTERM (outputs written)\n";
  return out;
}

}  // namespace

std::vector<FlagSpec> view_flags() {
  return {{"view", "", "show entity 0 live in a window (needs DISPLAY); closing it stops the run"},
          {"screenshot", "FILE.png",
           "with --view: a picture of the window at the end, and the "
           "state it shows in FILE.png.json"}};
}

std::vector<FlagSpec> pipeline_flags() {
  return {{"ticks", "N", "ticks to run (run.ticks)"},
          {"episodes", "N", "run until N episodes have finished (run.episodes)"},
          {"policy", "NAME", "which of the pipeline's policies acts (run.policy)"},
          {"seed", "S", "seed of every random stream (run.seed)"},
          {"entities", "N", "environment instances (run.entities)"},
          {"executor", "serial|tbb", "executor (run.executor)"},
          {"workers", "W", "tbb workers (run.workers); W > 1 selects tbb"},
          {"mode", "NAME", "one of the pipeline's modes (its `modes:` section)"},
          {"method", "NAME", "the learning rule, pipelines/methods/NAME.yaml (ohprl methods)"},
          {"operator", "NAME",
           "the simulated operator's profile, pipelines/operators/NAME.yaml (ohprl operators)"},
          {"set", "KEY=VALUE", "override any key, e.g. systems.controller.params.kp_position=300",
           true}};
}

std::vector<ConfigOverride> pipeline_overrides(const Args& args) {
  // the numbers a run cannot use are refused here, naming the flag (0 episodes would run until
  // run.ticks, say)
  const struct {
    const char* flag;
    long long least;
  } numeric[] = {{"ticks", 1}, {"episodes", 1}, {"seed", 0}, {"entities", 1}, {"workers", 1}};
  for (const auto& n : numeric) (void)args.integer(n.flag, n.least);
  std::vector<ConfigOverride> out;
  for (const char* flag :
       {"ticks", "episodes", "policy", "seed", "entities", "executor", "workers"}) {
    if (auto value = args.value(flag)) {
      out.push_back({std::string("run.") + flag, *value, "--" + std::string(flag) + " " + *value});
    }
  }
  if (auto method = args.value("method")) out.push_back({"method", *method, "--method " + *method});
  if (auto profile = args.value("operator")) {
    out.push_back({"operator", *profile, "--operator " + *profile});
  }
  if (auto workers = args.value("workers"); workers && !args.has("executor") && *workers != "1") {
    out.push_back({"run.executor", "tbb", "--workers " + *workers});
  }
  const std::vector<ConfigOverride> sets = set_overrides(args);
  out.insert(out.end(), sets.begin(), sets.end());
  return out;
}

std::vector<ConfigOverride> set_overrides(const Args& args) {
  std::vector<ConfigOverride> out;
  for (const std::string& text : args.values("set")) out.push_back(parse_override(text));
  return out;
}

sessions::PipelineChoice recording_choice(const Args& args) {
  sessions::PipelineChoice choice = pipeline_choice(args);
  auto& o = choice.overrides;
  o.erase(std::remove_if(o.begin(), o.end(),
                         [](const ConfigOverride& c) { return c.path == "run.episodes"; }),
          o.end());
  return choice;
}

sessions::PipelineChoice pipeline_choice(const Args& args, bool positional) {
  return {positional ? args.positional(0) : std::string(), args.value("mode").value_or(""),
          pipeline_overrides(args)};
}

int run_main(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "help" || argv[0] == "--help" || argv[0] == "-h") {
    if (argv.size() > 1) {
      for (const Command& c : all_commands()) {
        if (c.spec.name == argv[1]) {
          std::cout << c.spec.help();
          return kExitOk;
        }
      }
      std::cerr << "ohprl: no command '" << argv[1] << "'\n\n" << overview();
      return kExitUsage;
    }
    (argv.empty() ? std::cerr : std::cout) << overview();
    return argv.empty() ? kExitUsage : kExitOk;
  }
  if (argv[0] == "--version") {
    std::cout << "ohprl " OHPRL_VERSION "\n";
    return kExitOk;
  }
  for (const Command& c : all_commands()) {
    if (c.spec.name != argv[0]) continue;
    try {
      const Args args(c.spec, {argv.begin() + 1, argv.end()});
      if (args.help_requested()) {
        std::cout << c.spec.help();
        return kExitOk;
      }
      (void)nn::gemm_backend();  // a bad OHPRL_GEMM is refused before any work starts
      return c.run(args);
    } catch (const UsageError& e) {
      std::cerr << e.what() << "\n";
      return kExitUsage;
    } catch (const ConfigError& e) {
      std::cerr << e.what() << "\n";
      return kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "ohprl " << c.spec.name << ": error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  std::cerr << "ohprl: unknown command '" << argv[0] << "'\n\n" << overview();
  return kExitUsage;
}

}  // namespace ohprl::cli
