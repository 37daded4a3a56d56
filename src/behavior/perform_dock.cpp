#include "behavior/perform_dock.hpp"

namespace gremlins::behavior {

void PerformDock::start() {
  x_.act.request(x_.mem.partner, MissionRequest::will_dock, 0);
  x_.act.perform_dock(x_.mem.partner);
}

void PerformDock::dock_result(bool ok) {
  if (ok) {
    complete();
  } else {
    x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
    fail();
  }
}

}  // namespace gremlins::behavior
