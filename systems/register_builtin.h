// Every system type that ships with ohprl, by name. A new system adds one line here.
#pragma once

#include "engine/pipeline/system_registry.h"

namespace ohprl {

void register_builtin_systems(SystemRegistry& registry);

/// A registry with every built-in type.
[[nodiscard]] const SystemRegistry& builtin_registry();

}  // namespace ohprl
