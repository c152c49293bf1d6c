# SPDX-License-Identifier: GPL-3.0-or-later
target_sources(loco_core PRIVATE
  cpgkind.h cpgkind.cpp
  parameterlayout.h
  cpg.h cpg.cpp
  sinecpg.h sinecpg.cpp
  nonlinearcpg.h nonlinearcpg.cpp
  travellingwave.h travellingwave.cpp
)
