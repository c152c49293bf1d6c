# SPDX-License-Identifier: GPL-3.0-or-later
foreach(unit evaluator failuretraining optimizationrun optimizationrequest startedoptimizer mirrorsharing physicsranges)
  add_executable(test_${unit} ${CMAKE_CURRENT_LIST_DIR}/test_${unit}.cpp)
  target_link_libraries(test_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${unit} TEST_PREFIX "optim." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# Failure training against healthy training at 4,032 true evaluations per
# robot (about 130 s of CPU each; a high COST starts them first): label
# slow, which the sanitizer suite leaves out (.ci/run); the step search
# itself is tested there by optim.CmaesStepSearch and optim.StartedOptimizer.
add_executable(test_failuretrainingrun ${CMAKE_CURRENT_LIST_DIR}/test_failuretrainingrun.cpp)
target_link_libraries(test_failuretrainingrun PRIVATE loco_core GTest::gtest_main)
target_compile_definitions(test_failuretrainingrun PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_failuretrainingrun TEST_PREFIX "optim." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS slow COST 10000)

# The gait library builder (docs/gait-library.md): a few small snake3
# libraries on the real simulator.
add_executable(test_gaitlibrarybuilder ${CMAKE_CURRENT_LIST_DIR}/test_gaitlibrarybuilder.cpp)
target_link_libraries(test_gaitlibrarybuilder PRIVATE loco_core GTest::gtest_main)
target_compile_definitions(test_gaitlibrarybuilder PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_gaitlibrarybuilder TEST_PREFIX "optim." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
