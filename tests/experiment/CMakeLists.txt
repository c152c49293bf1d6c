# SPDX-License-Identifier: GPL-3.0-or-later
# The experiment runner's tests (ctest names experiment.*), then the report's.
add_executable(test_experiment_spec test_experimentspec.cpp)
target_link_libraries(test_experiment_spec PRIVATE loco_core GTest::gtest_main)
target_compile_definitions(test_experiment_spec PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_experiment_spec
  TEST_PREFIX "experiment."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS experiment TIMEOUT 120)

add_executable(test_experiment_cli test_experimentcli.cpp studysupport.h)
target_link_libraries(test_experiment_cli PRIVATE loco::flags Qt6::Core GTest::gtest_main)
target_compile_definitions(test_experiment_cli PRIVATE
  LOCO_BIN="$<TARGET_FILE:loco>"
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_experiment_cli loco)
gtest_discover_tests(test_experiment_cli
  TEST_PREFIX "experiment."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS experiment TIMEOUT 300)

# mpirun against a single process: only where loco is built with MPI and
# mpirun exists; label "mpi" so the sanitizer run can leave it out (-LE mpi).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(test_experiment_mpi test_experimentmpi.cpp studysupport.h)
  target_link_libraries(test_experiment_mpi PRIVATE loco::flags Qt6::Core GTest::gtest_main)
  target_compile_definitions(test_experiment_mpi PRIVATE
    LOCO_BIN="$<TARGET_FILE:loco>"
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOCO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_experiment_mpi loco)
  gtest_discover_tests(test_experiment_mpi
    TEST_PREFIX "experiment."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS mpi TIMEOUT 300)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/report.cmake)
