# SPDX-License-Identifier: GPL-3.0-or-later
# Refinement of a gait on the robot in a few trials (docs/refinement.md):
# CMA-ES, NLopt's BOBYQA and dlib's global search behind one interface.
target_sources(loco_core PRIVATE
  trialoptimizer.h trialoptimizer.cpp
  objectivebridge.h objectivebridge.cpp
  cmaestrialoptimizer.h cmaestrialoptimizer.cpp
  bobyqatrialoptimizer.h bobyqatrialoptimizer.cpp
  lipotrialoptimizer.h lipotrialoptimizer.cpp
  parameterset.h parameterset.cpp
  planttrial.h planttrial.cpp
  refinementrecord.h refinementrecord.cpp
  refinement.h refinement.cpp
  robotrefinement.h robotrefinement.cpp
)
# Debian's libnlopt-cxx-dev and libdlib-dev, through their pkg-config files.
pkg_check_modules(LOCO_NLOPT REQUIRED IMPORTED_TARGET GLOBAL nlopt)
pkg_check_modules(LOCO_DLIB REQUIRED IMPORTED_TARGET GLOBAL dlib-1)
target_link_libraries(loco_core PRIVATE PkgConfig::LOCO_NLOPT PkgConfig::LOCO_DLIB)
