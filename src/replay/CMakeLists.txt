# The HTML replay (`gremlins replay`): a trace packed into one self-contained page. A tool
# over the trace format, above the experiment framework; the page template is compiled in
# (replay_page.hpp).
add_library(gremlins_replay replay_pack.cpp replay_page.cpp)
gremlins_layer(gremlins_replay replay)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html GREMLINS_REPLAY_PAGE_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.html)
configure_file(replay_page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/replay/replay_page_template.hpp @ONLY)
target_include_directories(gremlins_replay PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gremlins_replay PUBLIC gremlins_sim gremlins_world)
