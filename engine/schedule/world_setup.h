// Fills a world with what a schedule declares, then runs every system's prepare().
#pragma once

#include "engine/core/world.h"
#include "engine/schedule/schedule.h"

namespace ohprl {

/// Creates a value-initialised array for every declared component and a default instance of
/// every default-constructible declared resource, runs prepare() of each system (first those
/// that create data, then the rest, each group in schedule order), and checks that every
/// declared resource then exists. Data already in the world is kept
/// (a test may put its own inputs there first). Throws ConfigError naming the system otherwise,
/// and for std::invalid_argument from a prepare() (a parameter only the world can check).
/// Then runs the observe phase's after_reset systems once for every entity: the prepare() of a
/// task's reset placed them all, and the first decision needs their first observation.
void populate_world(const Schedule& schedule, World& world);

/// Runs every system's finish() once, in schedule order (after the last tick of a run).
void finish_systems(const Schedule& schedule, World& world);

}  // namespace ohprl
