// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "robotplant.h"
#include "servoeffects.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace loco {

// A robot plant seen through real servos (servoeffects.h), around any other
// plant (ODE or MuJoCo). On the way in, per module: the command waits
// latencyMs in a queue, then passes the play of the backlash (the output
// follows the motor only once the motor has taken up the play), then the
// deadband (an error within it is not acted on: the servo holds where it
// is). On the way out the reported angle gets seeded Gaussian noise, then
// the encoder's quantisation; rates and the pose are the inner plant's.
class ServoEffectPlant final : public RobotPlant
{
public:
    ServoEffectPlant(std::unique_ptr<RobotPlant> inner, const ServoEffects &effects);

    void reset() override;
    void step(std::span<const double> targets) override;
    void setFailures(const FailureScenario &failures) override { m_inner->setFailures(failures); }

    const std::vector<double> &angles() const override { return m_reported; }
    const std::vector<double> &rates() const override { return m_inner->rates(); }
    PlantPose pose() const override { return m_inner->pose(); }
    double dt() const override { return m_inner->dt(); }
    int moduleCount() const override { return m_inner->moduleCount(); }
    const std::string &lastProblem() const override { return m_inner->lastProblem(); }
    int resets() const override { return m_inner->resets(); }

    // Steps a command waits before it acts: latency rounded to whole steps.
    int delaySteps() const { return m_delaySteps; }
    const RobotPlant &inner() const { return *m_inner; }

private:
    void clearState();
    void report();
    double gaussian();

    std::unique_ptr<RobotPlant> m_inner;
    ServoEffects m_effects;
    int m_delaySteps = 0;
    std::deque<std::vector<double>> m_queue;       // commands not yet acting, oldest first
    std::vector<double> m_output;                  // per module: where the play lets the output be
    std::vector<std::optional<double>> m_held;     // per module: the angle held inside the deadband
    std::vector<double> m_effective;               // what the inner plant is told this step
    std::vector<double> m_reported;
    std::uint64_t m_random = 0;
    std::optional<double> m_spareGaussian;
};

} // namespace loco
