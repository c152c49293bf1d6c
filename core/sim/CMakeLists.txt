# SPDX-License-Identifier: GPL-3.0-or-later
target_sources(loco_core PRIVATE
  simconfig.h simconfig.cpp
  robotmodel.h robotmodel.cpp
  heading.h heading.cpp
  odeworld.h odeworld.cpp
  steprandom.h steprandom.cpp
  plausibilityguard.h plausibilityguard.cpp
  failurescenario.h failurescenario.cpp
  physicsranges.h physicsranges.cpp
  trajectory.h trajectory.cpp
  spectrum.h spectrum.cpp
  motorcommand.h motorcommand.cpp
  simulator.h simulator.cpp
  barereplay.h barereplay.cpp
  robotplant.h modulescales.h servoeffects.h
  steppingsession.h steppingsession.cpp
  servoeffectplant.h servoeffectplant.cpp
  worldsnapshot.h
)
# The amplitude spectrum of recorded signals (FFTW).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)
target_link_libraries(loco_core PRIVATE PkgConfig::FFTW3)
