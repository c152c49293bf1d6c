// SPDX-License-Identifier: GPL-3.0-or-later
#include "structuredstarts.h"

#include "cpg/cpg.h"
#include "cpg/parameterlayout.h"

#include <cmath>
#include <numbers>

namespace loco {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kInside = 0.9; // of the amplitude and frequency bounds

double wrap(double phase)
{
    phase = std::fmod(phase, kTwoPi);
    return phase < 0 ? phase + kTwoPi : phase;
}

// Phase of module `m` in the wave along the motion axis (x).
double axisPhase(const Module &m, double c)
{
    double phase = std::numbers::pi / c * m.col;
    switch (m.orientation.head) {
    case Direction::East: break;
    case Direction::West: phase += std::numbers::pi; break;
    case Direction::North: phase += std::numbers::pi / 2; break;
    case Direction::South: phase -= std::numbers::pi / 2; break;
    }
    return wrap(phase);
}

} // namespace

std::vector<Eigen::VectorXd> structuredStarts(const Organism &organism, CpgKind kind)
{
    const int m = organism.moduleCount();
    const std::vector<ParameterSpec> specs = cpgParameterSpecs(kind, m);
    std::vector<Eigen::VectorXd> starts;
    if (specs.empty())
        return starts;
    // Every kind lays out f, amplitude, phase for each module first (ParameterLayout).
    using L = ParameterLayout;
    const double frequency = kInside * specs[L::frequency(0)].upper;
    const double amplitude = kInside * specs[L::amplitude(0)].upper;
    for (const double c : {-2.0, -3.0, -4.0, 2.0, 3.0, 4.0}) {
        for (const bool alongAxis : {false, true}) {
            Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(specs.size()));
            for (int i = 0; i < m; ++i) {
                const Module &module = organism.modules()[static_cast<std::size_t>(i)];
                const auto k = static_cast<std::size_t>(i);
                x[static_cast<Eigen::Index>(L::frequency(k))] = frequency;
                x[static_cast<Eigen::Index>(L::amplitude(k))] = amplitude;
                x[static_cast<Eigen::Index>(L::phase(k))] =
                    alongAxis ? axisPhase(module, c) : wrap(std::numbers::pi / c * (i + 1));
            }
            starts.push_back(std::move(x));
        }
    }
    return starts;
}

} // namespace loco
