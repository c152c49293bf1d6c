// SPDX-License-Identifier: GPL-3.0-or-later
// A trial's motion from a known pose trace (core/hardware/trialmeasurement.h).
#include "hardware/trialmeasurement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace loco;

namespace {

// 50 Hz from t0 to t1: x = 0.03 t (3 cm/s), y = 0.01 t, heading turning at w rad/s, wrapped to (-π, π].
std::vector<PoseSample> walk(double t0, double t1, double w = 0.1)
{
    std::vector<PoseSample> trace;
    for (int i = 0; t0 + i * 0.02 <= t1 + 1e-9; ++i) {
        const double t = t0 + i * 0.02;
        trace.push_back({t, 0.03 * t, 0.01 * t, std::remainder(w * t, 2 * std::numbers::pi)});
    }
    return trace;
}

} // namespace

TEST(TrialMeasurement, DxDyAndHeadingOfAKnownTrace)
{
    const auto trace = walk(0, 12);
    // Start and end between samples: interpolated, not rounded to a sample.
    const auto m = measureTrial(trace, 1.005, 11.005);
    ASSERT_TRUE(m) << m.error().toString();
    EXPECT_NEAR(m->dx, 0.30, 1e-9);
    EXPECT_NEAR(m->dy, 0.10, 1e-9);
    EXPECT_NEAR(m->dheading, 1.0, 1e-9);
    EXPECT_EQ(m->samples, 500u);
}

TEST(TrialMeasurement, HeadingIsUnwrappedPastPi)
{
    // 1 rad/s for 10 s turns 10 rad: the wrapped trace jumps at ±π three times.
    const auto m = measureTrial(walk(0, 10, 1.0), 0, 10);
    ASSERT_TRUE(m) << m.error().toString();
    EXPECT_NEAR(m->dheading, 10.0, 1e-9);
}

TEST(TrialMeasurement, FitnessIsTheSimulatorsTaskFitness)
{
    const auto m = measureTrial(walk(0, 10, 0.05), 0, 10);
    ASSERT_TRUE(m);
    // Forward, a = 1, b = 2, 0.1 m modules: 0.3 m = 3 module lengths, 0.5 rad turned.
    EXPECT_NEAR(trialFitness(*m, Task::Forward, FitnessWeights{}, 0.1), 3.0 - 2 * 0.5, 1e-9);
    EXPECT_DOUBLE_EQ(trialFitness(*m, Task::Forward, FitnessWeights{}, 0.1),
                     taskFitness(Task::Forward, m->toMotion(), FitnessWeights{}, 0.1));
}

TEST(TrialMeasurement, TooFewSamplesIsAnError)
{
    const std::vector<PoseSample> trace{{0, 0, 0, 0}, {0.1, 0.01, 0, 0}, {0.2, 0.02, 0, 0}};
    const auto m = measureTrial(trace, 0, 0.2);
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().message.find("3 pose samples"), std::string::npos) << m.error().message;
    EXPECT_FALSE(measureTrial({}, 0, 1));
}

TEST(TrialMeasurement, AGapInTheWindowIsAnError)
{
    auto trace = walk(0, 10);
    // The tracker lost the robot from 4 s to 4.5 s.
    std::erase_if(trace, [](const PoseSample &s) { return s.t > 4.0 && s.t < 4.5; });
    const auto m = measureTrial(trace, 1, 9);
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().message.find("gap of 0.5"), std::string::npos) << m.error().message;
    // Outside the window it does not matter.
    EXPECT_TRUE(measureTrial(trace, 5, 9));
}

TEST(TrialMeasurement, TraceEndingBeforeTheTrialIsAnError)
{
    const auto m = measureTrial(walk(0, 8), 1, 9);
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().message.find("before the end"), std::string::npos) << m.error().message;
}
