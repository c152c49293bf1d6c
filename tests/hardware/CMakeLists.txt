# SPDX-License-Identifier: GPL-3.0-or-later
# Hardware link: codec and robot state machine (unit), and loco against the
# real loco-robotd over loopback TCP and a socat pty pair (integration).
foreach(unit codec session pairingstore librarybundle gaitswitcher sessionlibrary)
  add_executable(test_hw_${unit} test_${unit}.cpp)
  target_link_libraries(test_hw_${unit} PRIVATE loco_core GTest::gtest_main)
  target_compile_definitions(test_hw_${unit} PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_hw_${unit} TEST_PREFIX "hardware.${unit}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()

# Pose sources (docs/pose-source.md) and trial measurement: the line
# protocol in plain C++, its TCP and UDP sources on real loopback sockets.
foreach(unit posesource trialmeasurement)
  add_executable(test_hw_${unit} test_${unit}.cpp)
  target_link_libraries(test_hw_${unit} PRIVATE loco_core Qt6::Network GTest::gtest_main)
  gtest_discover_tests(test_hw_${unit} TEST_PREFIX "hardware.${unit}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()

# Against the real loco-robotd: the link (test_link.cpp) and its security
# (test_linksecurity.cpp: pairing, signed frames, one controller), its
# tracker and reset request (test_tracker.cpp), trials (test_trialrunner.cpp),
# the robot's own diagnosis of a module broken mid-walk (test_diagnosislink.cpp),
# gait libraries and the switch on the robot (test_library.cpp), its clock
# through a stall of its process (test_robotclock.cpp).
foreach(unit link linksecurity robotprofile tracker trialrunner diagnosislink library robotclock)
  add_executable(test_hw_${unit} test_${unit}.cpp robotdrunner.h eventloop.h)
  target_link_libraries(test_hw_${unit} PRIVATE loco_core Qt6::Network GTest::gtest_main)
  target_compile_definitions(test_hw_${unit} PRIVATE
    LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOCO_BIN="$<TARGET_FILE:loco>"
    LOCO_ROBOTD="$<TARGET_FILE:loco-robotd>")
  add_dependencies(test_hw_${unit} loco loco-robotd)
  gtest_discover_tests(test_hw_${unit} TEST_PREFIX "hardware.${unit}." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "LC_ALL=C.UTF-8" LABELS hardware TIMEOUT 300)
endforeach()

# The robot's own failure diagnosis on recorded walks of the real plants
# (ODE, and MuJoCo where it is built).
add_executable(test_hw_modulediagnoser test_modulediagnoser.cpp)
target_link_libraries(test_hw_modulediagnoser PRIVATE loco_core GTest::gtest_main)
if(TARGET loco_mujoco)
  target_link_libraries(test_hw_modulediagnoser PRIVATE loco_mujoco)
endif()
target_compile_definitions(test_hw_modulediagnoser PRIVATE LOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_hw_modulediagnoser TEST_PREFIX "hardware.modulediagnoser." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)
