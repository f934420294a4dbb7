// What keeps ohprl's figures readable side by side: each method's colour, the same in every
// figure (a method's `_shared` form and its variants take its colour, with their own dash), and
// the tasks' and metrics' names as the paper writes them.
#pragma once

#include <string>

namespace ohprl::sessions {

/// The palette index (engine/plot/line_plot.h) of a method: ohprl's own methods in a fixed
/// order, a `NAME_shared` form as NAME, any other name by a stable hash.
[[nodiscard]] int method_colour(const std::string& method);

/// The task's name as the paper writes it ("Move Sand Bag"); another name as it is.
[[nodiscard]] std::string task_title(const std::string& task);

}  // namespace ohprl::sessions
