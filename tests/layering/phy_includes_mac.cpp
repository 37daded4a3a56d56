// Must NOT compile: the PHY sits below the MAC, so the MAC's headers are not visible to
// it (tests/CMakeLists.txt checks that building this fails for that reason).
#include "mac/mac.hpp"
