add_library(loco_core STATIC
  error.h error.cpp
  qtstring.h
  atomicfile.h atomicfile.cpp
  organism/orientation.h organism/orientation.cpp
  organism/organism.h organism/organism.cpp
  organism/gridlimits.h
  organism/gridparser.h organism/gridparser.cpp
  organism/gridvalidator.h organism/gridvalidator.cpp
  organism/gridwriter.h organism/gridwriter.cpp
  organism/gridfile.h organism/gridfile.cpp
  organism/parametercounts.h
  render/modulecolors.h render/modulecolors.cpp
)
# Each engine folder adds its own sources to loco_core.
add_subdirectory(cpg)
add_subdirectory(sim)
add_subdirectory(fitness)
add_subdirectory(gait)
add_subdirectory(optim)
add_subdirectory(render)
# Later areas add their sources to loco_core from their own list files.
include(${CMAKE_CURRENT_SOURCE_DIR}/hardware/hardware.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/export/export.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/experiment/experiment.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/experiment/statistics.cmake OPTIONAL)
target_include_directories(loco_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loco_core
  PUBLIC loco::flags Qt6::Core Eigen3::Eigen PkgConfig::ODE
  PRIVATE PkgConfig::OSMESA)
if(NOT LOCO_FUZZ)
  # Only core/hardware may use these; linked here so the dependency set is proven.
  target_link_libraries(loco_core PRIVATE Qt6::Network Qt6::SerialPort)
endif()
