# The experiment runner: spec, run plan and seeding, one run's execution, the
# study directory and the local scheduler (plain C++ and QtCore; MPI lives in app/cli).
target_sources(loco_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/experimentspec.h ${CMAKE_CURRENT_LIST_DIR}/experimentspec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plannedrun.h ${CMAKE_CURRENT_LIST_DIR}/plannedrun.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study.h ${CMAKE_CURRENT_LIST_DIR}/study.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runresult.h ${CMAKE_CURRENT_LIST_DIR}/runresult.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runexecution.h ${CMAKE_CURRENT_LIST_DIR}/runexecution.cpp
  ${CMAKE_CURRENT_LIST_DIR}/studydirectory.h ${CMAKE_CURRENT_LIST_DIR}/studydirectory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runscheduler.h ${CMAKE_CURRENT_LIST_DIR}/runscheduler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/localscheduler.h ${CMAKE_CURRENT_LIST_DIR}/localscheduler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/experimentoptions.h
)
