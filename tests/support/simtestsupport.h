#pragma once

#include "cpg/travellingwave.h"
#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace loco::test {

inline Organism robot(const std::string &name)
{
    GridParseResult r = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
    EXPECT_TRUE(r.ok()) << name;
    return r.organism;
}

inline Organism fromGrid(const std::string &text)
{
    GridParseResult r = parseGrid(text, "test.grid");
    EXPECT_TRUE(r.ok()) << text;
    return r.organism;
}

// The forward travelling wave of `loco gait wave` (kForwardWave).
using loco::forwardWave;

inline const char *const kShippedRobots[] = {"snake3", "snake4", "snake5", "cross", "s-shape", "quadruped", "lizard"};

} // namespace loco::test
