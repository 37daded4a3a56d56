add_library(gremlins_phy
  channel.cpp
  clean_decode.cpp
  data_slicer.cpp
  framing.cpp
  path_loss.cpp
  sync_analysis.cpp
  transceiver.cpp
  uart_receiver.cpp)
target_link_libraries(gremlins_phy PUBLIC gremlins_des)
gremlins_layer(gremlins_phy phy)
