// The system interface. A system is a const transform over declared data: it keeps no state of
// its own between ticks (state lives in components and resources), which is what makes isolated
// tests, replays and parallel runs safe.
#pragma once

#include "engine/core/declaration.h"

namespace ohprl {

class SystemContext;

class System {
 public:
  virtual ~System() = default;

  /// States phase, period and the data read and written. Called once, when the schedule is built.
  virtual void declare(Declaration& declaration) const = 0;

  /// Called once before the first tick, in schedule order and on one thread: create resources
  /// sized from parameters, give entities their initial state. Same access rules as run().
  virtual void prepare(SystemContext& /*context*/) const {}

  /// One tick's work.
  virtual void run(SystemContext& context) const = 0;

  /// Called once after the last tick, however the run ended (a quota, Ctrl-C, an error in
  /// another system): write out what the run collected. Same access rules as run().
  virtual void finish(SystemContext& /*context*/) const {}
};

}  // namespace ohprl
