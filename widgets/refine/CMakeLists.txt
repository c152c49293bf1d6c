# SPDX-License-Identifier: GPL-3.0-or-later
# Hardware ▸ Refine on robot…: a gait refined in a few trials on the robot
# (docs/refinement.md).
target_sources(loco_widgets PRIVATE
  refinedialog.h refinedialog.cpp
  refineplot.h refineplot.cpp
)
