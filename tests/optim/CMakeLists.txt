# SPDX-License-Identifier: GPL-3.0-or-later
# Each optimizer's tests add themselves from their own .cmake file.
include(${CMAKE_CURRENT_LIST_DIR}/pso.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/ga.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/cmaes.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/driver.cmake)
