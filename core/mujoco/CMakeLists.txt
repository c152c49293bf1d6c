# SPDX-License-Identifier: GPL-3.0-or-later
# loco_mujoco: the MuJoCo robot plant (docs/robot-profile.md), apart from
# loco_core so that nothing but loco-robotd and its tests depends on MuJoCo
# (Debian libmujoco-dev). The library and header directly: Debian's
# mujocoConfig.cmake names a qhull include directory that package does not
# install, which fails the generate step.
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR)
  add_library(loco_mujoco STATIC
    mujocoplant.h mujocoplant.cpp
    mujocomodel.h mujocomodel.cpp
  )
  target_include_directories(loco_mujoco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(loco_mujoco SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(loco_mujoco PUBLIC loco_core ${MUJOCO_LIBRARY})
  target_compile_definitions(loco_mujoco INTERFACE LOCO_HAVE_MUJOCO=1)
else()
  message(STATUS "MuJoCo not found: loco-robotd without --engine mujoco (Debian libmujoco-dev)")
endif()
