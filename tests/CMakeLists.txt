# SPDX-License-Identifier: GPL-3.0-or-later
# One executable per unit; ctest runs them all. LOCO_SOURCE_DIR lets tests
# find robots/ and translations/ wherever the build tree is.
if(LOCO_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

include(GoogleTest)
add_subdirectory(core)
add_subdirectory(organism)
add_subdirectory(cli)
add_subdirectory(document)
add_subdirectory(widgets)
add_subdirectory(cpg)
add_subdirectory(sim)
add_subdirectory(fitness)
add_subdirectory(gait)
add_subdirectory(render)
add_subdirectory(optim)
add_subdirectory(bench)
add_subdirectory(hardware)
add_subdirectory(export)
add_subdirectory(mujoco)
add_subdirectory(experiment)
add_subdirectory(calibration)
add_subdirectory(refine)
add_subdirectory(shapes)
add_subdirectory(install)

# Every source file states its licence (tools/spdx-headers.sh adds the line).
add_test(NAME licence.spdxHeaders COMMAND ${PROJECT_SOURCE_DIR}/tools/spdx-headers.sh --check ${PROJECT_SOURCE_DIR})
set_tests_properties(licence.spdxHeaders PROPERTIES TIMEOUT 60)
