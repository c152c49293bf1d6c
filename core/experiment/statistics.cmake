# The study report's statistics and analyses (plain C++ and QtCore).
# Boost.Math is header-only (Debian libboost-math-dev): only its include path.
find_package(Boost REQUIRED)
target_sources(loco_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/statistics.h ${CMAKE_CURRENT_LIST_DIR}/statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analysisstudy.h ${CMAKE_CURRENT_LIST_DIR}/analysisstudy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analysiscsv.h ${CMAKE_CURRENT_LIST_DIR}/analysiscsv.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analysissweep.h ${CMAKE_CURRENT_LIST_DIR}/analysissweep.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analysiscomparison.h ${CMAKE_CURRENT_LIST_DIR}/analysiscomparison.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analysisfailures.h ${CMAKE_CURRENT_LIST_DIR}/analysisfailures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/analysisresults.h ${CMAKE_CURRENT_LIST_DIR}/analysisresults.cpp
)
target_include_directories(loco_core SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
