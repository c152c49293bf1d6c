# SPDX-License-Identifier: GPL-3.0-or-later
# The live 3D view: simulation and OSMesa rendering in a worker thread.
target_sources(loco_widgets PRIVATE
  simscene.h
  simulationworker.h simulationworker.cpp
  simview.h simview.cpp simviewpainting.cpp
  livemeasurement.h livemeasurement.cpp
  taskarrow.h taskarrow.cpp
  modulepicker.h modulepicker.cpp
  playbackbar.h playbackbar.cpp
)
