# SPDX-License-Identifier: GPL-3.0-or-later
# loco-robotd: the robot emulator (docs/protocol.md), the peer of every
# hardware test.
add_executable(loco-robotd
  main.cpp
  robotemulator.h robotemulator.cpp
  plantfactory.h plantfactory.cpp
  faultinjector.h faultinjector.cpp
  failschedule.h failschedule.cpp
  refusallog.h refusallog.cpp
  posetracker.h posetracker.cpp
)
target_link_libraries(loco-robotd PRIVATE loco_core Qt6::Network Qt6::SerialPort)
# --engine mujoco where MuJoCo is installed (core/mujoco).
if(TARGET loco_mujoco)
  target_link_libraries(loco-robotd PRIVATE loco_mujoco)
endif()
