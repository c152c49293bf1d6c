# One executable per unit; ctest runs them all. LOCO_SOURCE_DIR lets tests
# find robots/ and translations/ wherever the build tree is.
if(LOCO_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

include(GoogleTest)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(widgets)
add_subdirectory(cpg)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(optim)
add_subdirectory(bench)
foreach(area hardware export experiment)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The study report's statistics and analyses (core side).
include(${CMAKE_CURRENT_SOURCE_DIR}/experiment/report.cmake OPTIONAL)
