# SPDX-License-Identifier: GPL-3.0-or-later
# Hardware panel against the real robot emulator over loopback TCP.
add_executable(test_hardwarepanel test_hardwarepanel.cpp)
target_link_libraries(test_hardwarepanel PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_hardwarepanel PRIVATE
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
add_dependencies(test_hardwarepanel loco-robotd)
add_test(NAME gui.hardwarepanel COMMAND test_hardwarepanel)
set_tests_properties(gui.hardwarepanel PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 180)

# The dock's trials (a pose source, the read-out) against the real emulator with its tracker.
add_executable(test_trialbox test_trialbox.cpp)
target_link_libraries(test_trialbox PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_trialbox PRIVATE
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
add_dependencies(test_trialbox loco-robotd)
add_test(NAME gui.trialbox COMMAND test_trialbox)
set_tests_properties(gui.trialbox PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 180)

# "Adapt to failures on the robot": the toggle, the library push and the switches, against the real emulator.
add_executable(test_hardwareadaptation test_hardwareadaptation.cpp)
target_link_libraries(test_hardwareadaptation PRIVATE loco_widgets Qt6::Test)
target_compile_definitions(test_hardwareadaptation PRIVATE
  LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
add_dependencies(test_hardwareadaptation loco-robotd)
add_test(NAME gui.hardwareadaptation COMMAND test_hardwareadaptation)
set_tests_properties(gui.hardwareadaptation PROPERTIES ENVIRONMENT "${_gui_env}" TIMEOUT 180)
