# SPDX-License-Identifier: GPL-3.0-or-later
# Background jobs more than one dock uses: the worker thread every one-shot
# job runs in, and the simulation of one gait's signals (Failures, Hardware).
target_sources(loco_widgets PRIVATE
  jobthread.h
  signalsjob.h signalsjob.cpp
)
