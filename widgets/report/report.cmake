# The study report: QCustomPlot figures (PNG, SVG) and the self-contained report.html.
target_sources(loco_widgets PRIVATE
  report/reportfigure.h report/reportfigure.cpp
  report/sweepfigure.h report/sweepfigure.cpp
  report/comparisonfigure.h report/comparisonfigure.cpp
  report/failurefigure.h report/failurefigure.cpp
  report/reporthtml.h report/reporthtml.cpp
  report/studyreport.h report/studyreport.cpp
)
