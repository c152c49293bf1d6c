# SPDX-License-Identifier: GPL-3.0-or-later
# The MuJoCo robot plant (core/mujoco): built where MuJoCo is.
if(TARGET loco_mujoco)
  add_executable(test_mujocoplant test_mujocoplant.cpp ../support/simtestsupport.h)
  target_link_libraries(test_mujocoplant PRIVATE loco_mujoco GTest::gtest_main)
  target_compile_definitions(test_mujocoplant PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_mujocoplant TEST_PREFIX "mujoco." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
