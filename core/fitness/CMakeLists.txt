target_sources(loco_core PRIVATE
  task.h task.cpp
  evaluation.h evaluation.cpp
)
