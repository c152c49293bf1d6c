// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the gait library tests build their libraries from: a shipped robot,
// a sine gait with one frequency and amplitude and a phase step per module,
// and a failure scenario from its text.
#include "gait/gait.h"
#include "organism/gridfile.h"
#include "sim/failurescenario.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace loco::librarytest {

inline Organism robot(const char *name)
{
    GridParseResult r = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
    EXPECT_TRUE(r.ok()) << name;
    return r.organism;
}

inline Gait sine(const Organism &o, double f, double a, double phaseStep)
{
    std::vector<double> p;
    for (int i = 0; i < o.moduleCount(); ++i)
        p.insert(p.end(), {f, a, phaseStep * i});
    return gaitFor(o, CpgKind::Sine, p);
}

inline FailureScenario scenario(const char *text)
{
    auto s = FailureScenario::parse(text, 0);
    EXPECT_TRUE(s) << text;
    return s ? *s : FailureScenario{};
}

} // namespace loco::librarytest
