# cmake -DROOT=src -DLAYERS=des,phy,... -P no_json_below_sim.cmake
# Fails if a C++ source of one of LAYERS includes nlohmann's JSON: the layers below sim
# have no JSON (the layering probes cannot catch it, the header being a system one).
string(REPLACE "," ";" layers "${LAYERS}")
set(found "")
foreach(layer IN LISTS layers)
  file(GLOB_RECURSE files ${ROOT}/${layer}/*.cpp ${ROOT}/${layer}/*.hpp)
  foreach(f IN LISTS files)
    file(STRINGS ${f} hits REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]nlohmann/")
    if(hits)
      list(APPEND found "${f}: ${hits}")
    endif()
  endforeach()
endforeach()
if(found)
  list(JOIN found "\n" text)
  message(FATAL_ERROR "JSON below sim:\n${text}")
endif()
message(STATUS "no source of ${LAYERS} includes nlohmann")
