# SPDX-License-Identifier: GPL-3.0-or-later
# Shape search (docs/shapes.md): what counts as the same robot, exhaustive
# enumeration, mutations, and the search that gives every candidate a gait
# by successive halving.
target_sources(loco_core PRIVATE
  shapekey.h shapekey.cpp
  shapeenumeration.h shapeenumeration.cpp
  placementtable.h placementtable.cpp
  shapemutation.h shapemutation.cpp
  shapesearch.h shapesearch.cpp
  shapesearchjson.h shapesearchjson.cpp
)
