# SPDX-License-Identifier: GPL-3.0-or-later
# Robots as grids of modules: parsing, validation, writing (docs/robot-format.md).
target_sources(loco_core PRIVATE
  orientation.h orientation.cpp
  organism.h organism.cpp
  gridlimits.h
  gridparser.h gridparser.cpp
  gridvalidator.h gridvalidator.cpp
  gridwriter.h gridwriter.cpp
  gridfile.h gridfile.cpp
  parametercounts.h
)
