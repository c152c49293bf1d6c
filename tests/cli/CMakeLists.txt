# SPDX-License-Identifier: GPL-3.0-or-later
foreach(unit cli cli_engine cli_optimize cli_headless cli_ranges cli_library cli_shapes)
  add_executable(test_${unit} test_${unit}.cpp clirunner.h)
  target_link_libraries(test_${unit} PRIVATE loco::flags Qt6::Gui GTest::gtest_main)
  target_compile_definitions(test_${unit} PRIVATE
    LOCO_BIN="$<TARGET_FILE:loco>"
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_${unit} loco)
endforeach()
gtest_discover_tests(test_cli
  TEST_PREFIX "cli."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS cli TIMEOUT 120)
gtest_discover_tests(test_cli_engine
  TEST_PREFIX "cli."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8;QT_QPA_PLATFORM=offscreen" LABELS cli TIMEOUT 300)
gtest_discover_tests(test_cli_optimize
  TEST_PREFIX "cli."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS cli TIMEOUT 600)
gtest_discover_tests(test_cli_headless
  TEST_PREFIX "cli."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS cli TIMEOUT 300)

# Every option that reads a file, through loco, loco-robotd and locostudio
# (FIFOs, folders, files over the limit, missing files).
add_executable(test_cli_files test_cli_files.cpp ../support/fifowriter.h ../hardware/robotdrunner.h)
target_link_libraries(test_cli_files PRIVATE loco_core Qt6::Network GTest::gtest_main)
target_compile_definitions(test_cli_files PRIVATE
  LOCO_BIN="$<TARGET_FILE:loco>"
  LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>"
  LOCOSTUDIO="$<TARGET_FILE:locostudio>"
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_files loco loco-robotd locostudio)
gtest_discover_tests(test_cli_files
  TEST_PREFIX "cli.files."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8;QT_QPA_PLATFORM=offscreen" LABELS cli TIMEOUT 600)
gtest_discover_tests(test_cli_ranges
  TEST_PREFIX "cli."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS cli TIMEOUT 300)
gtest_discover_tests(test_cli_library
  TEST_PREFIX "cli."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS cli TIMEOUT 300)
gtest_discover_tests(test_cli_shapes
  TEST_PREFIX "cli."
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS cli TIMEOUT 300)

# loco trial against the real loco-robotd with its tracker (docs/pose-source.md).
add_executable(test_cli_trial test_cli_trial.cpp ../hardware/robotdrunner.h)
target_link_libraries(test_cli_trial PRIVATE loco_core Qt6::Network GTest::gtest_main)
target_compile_definitions(test_cli_trial PRIVATE
  LOCO_BIN="$<TARGET_FILE:loco>"
  LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>"
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_trial loco loco-robotd)
gtest_discover_tests(test_cli_trial
  TEST_PREFIX "cli.trial."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS "cli;hardware" TIMEOUT 300)

# mpirun -n 3 loco library against one process: only where loco is built
# with MPI and mpirun exists; label "mpi" alone (the sanitizer run leaves it
# out; a quoted list of labels would not survive gtest_discover_tests).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(test_cli_librarympi test_cli_librarympi.cpp clirunner.h)
  target_link_libraries(test_cli_librarympi PRIVATE loco::flags Qt6::Core GTest::gtest_main)
  target_compile_definitions(test_cli_librarympi PRIVATE
    LOCO_BIN="$<TARGET_FILE:loco>"
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOCO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_cli_librarympi loco)
  gtest_discover_tests(test_cli_librarympi
    TEST_PREFIX "cli."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS mpi TIMEOUT 300)
  # mpirun -n 2 loco shapes: another robot for every shape (docs/shapes.md, "MPI").
  add_executable(test_cli_shapesmpi test_cli_shapesmpi.cpp clirunner.h)
  target_link_libraries(test_cli_shapesmpi PRIVATE loco::flags Qt6::Core GTest::gtest_main)
  target_compile_definitions(test_cli_shapesmpi PRIVATE
    LOCO_BIN="$<TARGET_FILE:loco>"
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOCO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_cli_shapesmpi loco)
  gtest_discover_tests(test_cli_shapesmpi
    TEST_PREFIX "cli."
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS mpi TIMEOUT 300)
endif()
