# SPDX-License-Identifier: GPL-3.0-or-later
# Refinement in a few trials (core/refine); the emulator's trials need MuJoCo.
if(TARGET loco_mujoco)
  add_executable(test_refinement test_refinement.cpp ../support/simtestsupport.h)
  target_link_libraries(test_refinement PRIVATE loco_mujoco GTest::gtest_main)
  target_compile_definitions(test_refinement PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_refinement TEST_PREFIX "refine." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
# loco refine through the real binary (its --emulate mujoco needs MuJoCo too).
if(TARGET loco_mujoco)
  add_executable(test_cli_refine test_cli_refine.cpp ../cli/clirunner.h)
  target_link_libraries(test_cli_refine PRIVATE loco::flags Qt6::Gui GTest::gtest_main)
  target_compile_definitions(test_cli_refine PRIVATE LOCO_BIN="$<TARGET_FILE:loco>" LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_cli_refine loco)
  gtest_discover_tests(test_cli_refine TEST_PREFIX "refine." PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" TIMEOUT 300)
endif()
# loco refine --to: the real loco-robotd (MuJoCo, --allow-reset, --tracker) over loopback.
if(TARGET loco_mujoco)
  add_executable(test_robot_refine test_robot_refine.cpp ../hardware/robotdrunner.h)
  target_link_libraries(test_robot_refine PRIVATE loco::flags Qt6::Core GTest::gtest_main)
  target_compile_definitions(test_robot_refine PRIVATE
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LOCO_BIN="$<TARGET_FILE:loco>" LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
  add_dependencies(test_robot_refine loco loco-robotd)
  gtest_discover_tests(test_robot_refine TEST_PREFIX "refine." PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS hardware TIMEOUT 300)
endif()
