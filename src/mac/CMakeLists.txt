add_library(gremlins_mac
  fake_radio.cpp
  mac.cpp
  messages.cpp
  phy_radio.cpp
  slot_timing.cpp)
target_link_libraries(gremlins_mac PUBLIC gremlins_phy gremlins_des)
gremlins_layer(gremlins_mac mac)
