# Writes OUT from the template IN with the tree's current `git describe`, at every build
# (not only when CMake configures), so a result's "build" field names the commit the
# binary was built from. OUT is replaced only when its text changes, so an unchanged tree
# recompiles nothing.
#   cmake -DIN=... -DOUT=... -DSRC=... -DGIT=... -DPROJECT_VERSION=... -DCMAKE_BUILD_TYPE=...
#         -P build_info.cmake
set(GREMLINS_GIT_DESCRIBE "unknown")
if(GIT)
  execute_process(COMMAND ${GIT} describe --always --dirty --tags
                  WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE _describe OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND NOT _describe STREQUAL "")
    set(GREMLINS_GIT_DESCRIBE "${_describe}")
  endif()
endif()
configure_file(${IN} ${OUT}.new @ONLY)
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.new ${OUT})
file(REMOVE ${OUT}.new)
