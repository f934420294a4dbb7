// ohprl keys DIR [--name NAME]: a CURVE keypair for the robot protocol and the actor-learner
// link (docs/robot-protocol.md): DIR/NAME.pub to hand to the other side, DIR/NAME.key kept here.
#include <iostream>
#include <stdexcept>

#include "apps/ohprl/commands.h"
#include "bridge/curve_keys.h"
#include "engine/core/errors.h"

namespace ohprl::cli {
namespace {

int keys(const Args& args) {
  const std::string directory = args.positional(0);
  const std::string name = args.value("name").value_or("ohprl");
  if (name.empty() || name.find('/') != std::string::npos) {
    throw UsageError("--name: a file name without '/', not '" + name + "'");
  }
  try {
    bridge::write_curve_keypair(directory, name, bridge::make_curve_keypair());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  } catch (const std::runtime_error& e) {
    throw RuntimeError(e.what());
  }
  std::cout << "wrote " << directory << "/" << name << ".pub (hand it to the other side) and "
            << directory << "/" << name << ".key (keep it here, readable by you only)\n";
  return kExitOk;
}

}  // namespace

Command keys_command() {
  CommandSpec spec;
  spec.name = "keys";
  spec.summary = "make a CURVE keypair for the robot protocol's authenticated, encrypted links";
  spec.positionals = {"DIR"};
  spec.flags = {{"name", "NAME", "the files' name: DIR/NAME.pub and DIR/NAME.key (default ohprl)"}};
  spec.details =
      "A server lets in only the clients whose .pub files it lists; a client needs the server's\n"
      ".pub. Existing files are never overwritten (docs/robot-protocol.md).\n"
      "Example: ohprl keys ~/.ohprl --name robot-server";
  return {spec, keys};
}

}  // namespace ohprl::cli
