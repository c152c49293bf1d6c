# SPDX-License-Identifier: GPL-3.0-or-later
# Failure panel, failure matrix and signals plot (the Gaits dock is gaits/).
target_sources(loco_widgets PRIVATE
  failurematrix.h
  failurematrixjob.h failurematrixjob.cpp
  failuremapplot.h failuremapplot.cpp
  failurematrixcsv.h failurematrixcsv.cpp
  failurepanel.h failurepanel.cpp
  signalsplot.h signalsplot.cpp
)
