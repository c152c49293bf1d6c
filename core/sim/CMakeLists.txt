target_sources(loco_core PRIVATE
  simconfig.h simconfig.cpp
  robotmodel.h robotmodel.cpp
  heading.h heading.cpp
  odeworld.h odeworld.cpp
  steprandom.h steprandom.cpp
  plausibilityguard.h plausibilityguard.cpp
  failurescenario.h failurescenario.cpp
  trajectory.h trajectory.cpp
  motorcommand.h motorcommand.cpp
  simulator.h simulator.cpp
  barereplay.h barereplay.cpp
  steppingsession.h steppingsession.cpp
  worldsnapshot.h
)
