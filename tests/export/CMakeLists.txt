# SPDX-License-Identifier: GPL-3.0-or-later
# Exports (docs/export.md): the URDF is checked by the real check_urdf, the C
# firmware compiled by the real C compiler and compared with core/cpg.
foreach(unit urdf cfirmware exportcli)
  add_executable(test_${unit} test_${unit}.cpp exportsupport.h)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE
    LOCO_BIN="$<TARGET_FILE:loco>"
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${unit}
    TEST_PREFIX "export."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS export TIMEOUT 120)
endforeach()
add_dependencies(test_exportcli loco)

# MuJoCo loads the URDF and the MJCF, and runs the wave in the MJCF; this test
# alone links MuJoCo (Debian libmujoco-dev). The library and header directly:
# Debian's mujocoConfig.cmake names a qhull include directory that package
# does not install, which fails the generate step.
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR)
  add_executable(test_mujoco test_mujoco.cpp exportsupport.h)
  target_include_directories(test_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(test_mujoco PRIVATE loco_core ${MUJOCO_LIBRARY} GTest::gtest_main)
  target_compile_definitions(test_mujoco PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_mujoco
    TEST_PREFIX "export."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS export TIMEOUT 120)
else()
  message(STATUS "MuJoCo not found: export.MuJoCo.* not built (Debian libmujoco-dev)")
endif()
