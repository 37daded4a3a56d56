// Must NOT compile: the behaviour layer reaches the radio only through its Comms
// interface; the MAC's headers are not visible to it.
#include "mac/sign_board.hpp"
