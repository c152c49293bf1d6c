# SPDX-License-Identifier: GPL-3.0-or-later
# The study report: QCustomPlot figures (PNG, SVG) and the self-contained
# report.html. Its own library, so `loco` links it without the studio's docks.
add_library(loco_report STATIC
  reportfigure.h reportfigure.cpp
  sweepfigure.h sweepfigure.cpp
  comparisonfigure.h comparisonfigure.cpp
  failurefigure.h failurefigure.cpp
  reporthtml.h reporthtml.cpp
  studyreport.h studyreport.cpp
)
target_link_libraries(loco_report PUBLIC loco_core loco_plot)
