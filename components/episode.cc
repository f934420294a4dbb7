#include "components/episode.h"

namespace ohprl {

const char* to_string(TaskEvent event) {
  switch (event) {
    case TaskEvent::none:
      return "none";
    case TaskEvent::success:
      return "success";
    case TaskEvent::tipped:
      return "tipped";
    case TaskEvent::knocked_aside:
      return "knocked_aside";
    case TaskEvent::table_force:
      return "table_force";
    case TaskEvent::left_table:
      return "left_table";
    case TaskEvent::dropped:
      return "dropped";
    case TaskEvent::time_limit:
      return "time_limit";
  }
  return "?";
}

}  // namespace ohprl
