add_library(gremlins_mac
  fake_radio.cpp
  mac.cpp
  mac_ar_tdma.cpp
  mac_election.cpp
  mac_follower.cpp
  mac_leader.cpp
  mac_sign_boards.cpp
  mac_sync_assigned.cpp
  messages.cpp
  phy_radio.cpp
  predictions.cpp
  slot_timing.cpp
  team.cpp
  team_series.cpp)
target_link_libraries(gremlins_mac PUBLIC gremlins_phy gremlins_des)
gremlins_layer(gremlins_mac mac)
