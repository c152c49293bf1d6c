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
add_subdirectory(hardware)
add_subdirectory(export)
add_subdirectory(experiment)
