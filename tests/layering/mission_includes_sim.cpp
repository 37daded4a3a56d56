// Must NOT compile: the mission layer assembles the robot system below sim; the
// experiment framework (schemas, JSON, kinds) is sim's and builds on mission, not the
// other way round.
#include "sim/schema.hpp"
