# The optimizer panel, its background job and the live progress plot.
target_sources(loco_widgets PRIVATE
  optimizer/optimizationjob.h optimizer/optimizationjob.cpp
  optimizer/modulegraphs.h
  optimizer/progressplot.h optimizer/progressplot.cpp
  optimizer/qcustomplotheader.h
  optimizer/plotexport.h optimizer/plotexport.cpp
  optimizer/historyfile.h optimizer/historyfile.cpp
  optimizer/optimizationform.h optimizer/optimizationform.cpp
  optimizer/physicsform.h optimizer/physicsform.cpp
  optimizer/optimizerpanel.h optimizer/optimizerpanel.cpp
)
