# The project file: robot, gaits, runs and settings in one .locoproj (docs/project-format.md).
target_sources(loco_widgets PRIVATE
  projectfile.h projectfile.cpp
)
