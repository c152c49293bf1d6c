# SPDX-License-Identifier: GPL-3.0-or-later
# Calibration of the simulator from a robot's telemetry (docs/calibration.md).
target_sources(loco_core PRIVATE
  probe.h probeset.h probeset.cpp
  calibrationrecording.h calibrationrecording.cpp
  plantrecorder.h plantrecorder.cpp
  calibrationreplay.h calibrationreplay.cpp
  calibrationfit.h calibrationfit.cpp
  calibrationfile.h calibrationfile.cpp
)
# The derivative-free local optimisers BOBYQA and Sbplx (Debian libnlopt-cxx-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET GLOBAL nlopt)
target_link_libraries(loco_core PRIVATE PkgConfig::NLOPT)
