# SPDX-License-Identifier: GPL-3.0-or-later
# The optimizer panel, its background job and the live progress plot.
target_sources(loco_widgets PRIVATE
  optimizationjob.h optimizationjob.cpp
  progressplot.h progressplot.cpp
  fitnessaxes.h fitnessaxes.cpp
  statusline.h statusline.cpp
  runcontrols.h runcontrols.cpp
  stoppedrun.h stoppedrun.cpp
  runstatustext.h runstatustext.cpp
  historyfile.h historyfile.cpp
  optimizationform.h optimizationform.cpp
  physicsform.h physicsform.cpp
  physicsrangesrow.h physicsrangesrow.cpp
  methodform.h methodform.cpp
  repeatseries.h repeatseries.cpp
  settingfieldname.h settingfieldname.cpp
  settingsbinding.h settingsbinding.cpp
  optimizerpanel.h optimizerpanel.cpp
)
