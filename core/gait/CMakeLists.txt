# SPDX-License-Identifier: GPL-3.0-or-later
target_sources(loco_core PRIVATE
  gait.h gait.cpp
  gaitlibrary.h gaitlibrary.cpp
  simconfigjson.h simconfigjson.cpp
  refinementsummary.h refinementsummary.cpp
)
