# SPDX-License-Identifier: GPL-3.0-or-later
target_sources(loco_core PRIVATE
  task.h task.cpp
  evaluation.h evaluation.cpp
)
