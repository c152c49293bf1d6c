# SPDX-License-Identifier: GPL-3.0-or-later
# Failure panel, failure matrix and signals plot (the Gaits dock is gaits/).
target_sources(loco_widgets PRIVATE
  failurematrix.h
  failurematrixjob.h failurematrixjob.cpp
  failuremapplot.h failuremapplot.cpp
  failurematrixcsv.h failurematrixcsv.cpp
  failurepanel.h failurepanel.cpp failurepanellibrary.cpp
  gaitlibraryjob.h gaitlibraryjob.cpp
  gaitlibrarydialog.h gaitlibrarydialog.cpp
  librarymatrix.h librarymatrix.cpp
  robotdiagnosisview.h robotdiagnosisview.cpp
  signalsplot.h signalsplot.cpp
)
