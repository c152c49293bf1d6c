# SPDX-License-Identifier: GPL-3.0-or-later
target_sources(loco_core PRIVATE
  bounds.h
  random.h random.cpp
  optimizer.h
  jsonvector.h jsonvector.cpp
  fitnessestimation.h fitnessestimation.cpp
  batchspreader.h
  evaluator.h evaluator.cpp
  threadpriority.h threadpriority.cpp
  failuretraining.h failuretraining.cpp
  failurematrix.h failurematrix.cpp
  locomotionproblem.h locomotionproblem.cpp
  progressrecord.h progressrecord.cpp
  optimizerfactory.h optimizerfactory.cpp
  requesterror.h requesterror.cpp
  methodcoefficients.h methodcoefficients.cpp
  optimizationrun.h optimizationrun.cpp
  optimizationrequest.h optimizationrequest.cpp
  defaultrequest.h
  bestgait.h bestgait.cpp
  gaitlibrarybuilder.h gaitlibrarybuilder.cpp
  rangespread.h rangespread.cpp
  hybridoptimizer.h hybridoptimizer.cpp
  structuredstarts.h structuredstarts.cpp
  mirrorsharing.h mirrorsharing.cpp
  startedoptimizer.h startedoptimizer.cpp
)
# The methods.
target_sources(loco_core PRIVATE
  particleswarm.h particleswarm.cpp
  geneticalgorithm.h geneticalgorithm.cpp undx.h undx.cpp
  cmaes.h cmaes.cpp
)
