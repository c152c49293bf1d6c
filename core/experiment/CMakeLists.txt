# SPDX-License-Identifier: GPL-3.0-or-later
# The experiment runner: spec, run plan and seeding, one run's execution, the
# study directory and the local scheduler (plain C++ and QtCore; MPI lives in app/cli).
target_sources(loco_core PRIVATE
  experimentspec.h experimentspec.cpp
  plannedrun.h plannedrun.cpp
  study.h study.cpp
  runresult.h runresult.cpp
  runexecution.h runexecution.cpp
  studydirectory.h studydirectory.cpp
  runscheduler.h runscheduler.cpp
  localscheduler.h localscheduler.cpp
  experimentoptions.h
)
# The study report's statistics and analyses (plain C++ and QtCore).
# Boost.Math is header-only (Debian libboost-math-dev): only its include path.
find_package(Boost REQUIRED)
target_sources(loco_core PRIVATE
  statistics.h statistics.cpp
  bestsofarspread.h bestsofarspread.cpp
  analysisstudy.h analysisstudy.cpp
  analysiscsv.h analysiscsv.cpp
  analysissweep.h analysissweep.cpp
  analysiscomparison.h analysiscomparison.cpp
  analysisfailures.h analysisfailures.cpp
  analysisresults.h analysisresults.cpp
)
target_include_directories(loco_core SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
