# SPDX-License-Identifier: GPL-3.0-or-later
add_library(loco_core STATIC
  error.h error.cpp
  qtstring.h
  atomicfile.h atomicfile.cpp
  result.h
  contract.h contract.cpp
  boundedfile.h boundedfile.cpp
  textposition.h textposition.cpp
)
# Each folder lists its own sources (docs/architecture.md: what each may include).
add_subdirectory(organism)
add_subdirectory(cpg)
add_subdirectory(sim)
add_subdirectory(fitness)
add_subdirectory(gait)
add_subdirectory(optim)
add_subdirectory(render)
add_subdirectory(hardware)
add_subdirectory(export)
add_subdirectory(experiment)
add_subdirectory(calibration)
add_subdirectory(refine)
add_subdirectory(shapes)
target_include_directories(loco_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loco_core
  PUBLIC loco::flags Qt6::Core Eigen3::Eigen PkgConfig::ODE
  PRIVATE PkgConfig::OSMESA ZLIB::ZLIB)
if(NOT LOCO_FUZZ)
  # Only core/hardware may use these; linked here so the dependency set is proven.
  target_link_libraries(loco_core PRIVATE Qt6::Network Qt6::SerialPort)
endif()
# Not part of loco_core: its own library, linked only by what needs MuJoCo.
add_subdirectory(mujoco)
