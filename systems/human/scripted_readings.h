// What the fake input devices of the tests share: a list of readings played back one per read,
// the last one held once the list is done (an empty list reads as a device at rest).
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace ohprl {

template <class Reading>
class ScriptedReadings {
 public:
  explicit ScriptedReadings(std::vector<Reading> script) : script_(std::move(script)) {}
  Reading next() {
    if (script_.empty()) return {};
    const Reading r = script_[std::min(next_, script_.size() - 1)];
    ++next_;
    return r;
  }

 private:
  std::vector<Reading> script_;
  std::size_t next_ = 0;
};

}  // namespace ohprl
