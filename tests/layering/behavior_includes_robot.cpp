// Must NOT compile: the behaviour layer depends on des only; it sees a chain through the
// GaitPlant interface (behavior/gait_executor.hpp), never the robot layer's plant models.
#include "robot/chain_plant.hpp"
