target_sources(loco PRIVATE exportcommand.h exportcommand.cpp)
