// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration fit against robots whose physics are known: an ODE plant
// with other settings than the studio's must come back as those settings.
#include "calibration/calibrationfit.h"
#include "calibration/plantrecorder.h"
#include "calibration/probeset.h"
#include "sim/steppingsession.h"

#include "../support/simtestsupport.h"

#include <cmath>

namespace loco {
namespace {

using test::robot;

// A robot of snake5's modules whose servos are softer and whose floor is
// more slippery than the studio's defaults (gain 5, friction 1).
SimConfig robotPhysics()
{
    SimConfig c;
    c.gain = 3.5;
    c.friction = 0.6;
    return c;
}

CalibrationRecording record(const Organism &organism, const SimConfig &physics, const ModuleScales &scales = {})
{
    SteppingSession plant(organism, physics, {}, scales);
    return recordFromPlant(plant, organism, calibrationProbes(organism.moduleCount(), 0.01, ProbeLength::Quick),
                           "plant:ode");
}

double relative(double value, double truth)
{
    return std::abs(value / truth - 1);
}

const FittedParameter &parameter(const CalibrationFit &fit, const std::string &name)
{
    for (const FittedParameter &p : fit.parameters) {
        if (p.name == name)
            return p;
    }
    ADD_FAILURE() << name << " not fitted";
    return fit.parameters.front();
}

// Gain is what the joint trajectories determine: within 3 %, and the fit
// says it is determined that well. Friction hardly moves a snake5's
// undulation (0.3-1.2 change its Δx by 2 %, docs/calibration.md,
// "Sensitivity"), so for friction the test asks what a user relies on:
// the whole-body displacements are predicted within 5 mm where the
// default physics miss them by centimetres.
TEST(CalibrationFit, RecoversGainAndFrictionOfAnOdeRobot)
{
    const Organism snake = robot("snake5");
    const CalibrationRecording recording = record(snake, robotPhysics());
    FitSettings settings;
    settings.parameters = {"gain", "friction"};
    const auto fit = fitCalibration(snake, recording, SimConfig{}, settings);
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    EXPECT_LT(relative(fit->after.gain, 3.5), 0.03) << fit->after.gain;
    const FittedParameter &gain = parameter(*fit, "gain");
    EXPECT_GT(gain.low, 0.97 * gain.value);
    EXPECT_LT(gain.high, 1.03 * gain.value);
    EXPECT_EQ(gain.before, 5.0);
    const FittedParameter &friction = parameter(*fit, "friction");
    EXPECT_NE(friction.value, 1.0);
    ASSERT_EQ(fit->residualsAfter.predicted.size(), 2u);
    for (std::size_t i = 0; i < fit->residualsAfter.predicted.size(); ++i) {
        const double recorded = fit->residualsAfter.recorded[i].forward;
        EXPECT_NEAR(fit->residualsAfter.predicted[i].forward, recorded, 0.005);
        EXPECT_GT(std::abs(fit->residualsBefore.predicted[i].forward - recorded), 0.02);
    }
    EXPECT_LT(fit->residualsAfter.cost, 0.2 * fit->residualsBefore.cost);
    EXPECT_LT(fit->residualsAfter.jointRms, 0.01);
    EXPECT_GT(fit->residualsBefore.jointRms, 0.03);
}

TEST(CalibrationFit, SameRecordingGivesABitIdenticalFit)
{
    const Organism snake = robot("snake3");
    const CalibrationRecording recording = record(snake, robotPhysics());
    FitSettings settings;
    settings.maxEvaluations = 40;
    const auto a = fitCalibration(snake, recording, SimConfig{}, settings);
    const auto b = fitCalibration(snake, recording, SimConfig{}, settings);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->after, b->after);
    EXPECT_EQ(a->residualsAfter.cost, b->residualsAfter.cost);
    EXPECT_NE(a->after, SimConfig{});
}

TEST(CalibrationFit, RefusesARecordingOfAnotherModuleCountAndUnknownFields)
{
    const CalibrationRecording recording = record(robot("snake3"), robotPhysics());
    EXPECT_FALSE(fitCalibration(robot("snake5"), recording, SimConfig{}, {}).ok());
    FitSettings settings;
    settings.parameters = {"contacts_per_pair"};
    const auto fit = fitCalibration(robot("snake3"), recording, SimConfig{}, settings);
    ASSERT_FALSE(fit.ok());
    EXPECT_NE(fit.error().message.find("contacts_per_pair"), std::string::npos);
}

} // namespace
} // namespace loco
