// Must NOT compile: the robot layer (plants, motors, batteries) sits below the behaviour
// layer, so the gait executor's headers are not visible to it.
#include "behavior/gait_executor.hpp"
