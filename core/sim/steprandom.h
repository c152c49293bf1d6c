// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace loco {

// The random numbers ODE's dWorldQuickStep draws to shuffle its constraint
// rows, made a property of each world instead of the process.
//
// ODE draws them with dRandInt() from one process-wide seed, so two worlds
// stepping in two threads change each other's shuffles and results depend on
// timing. LocoStudio defines dRandInt() itself (steprandom.cpp; the dynamic
// linker binds ODE's own call to it, as it binds any program's definition of
// a library function): while a world steps, dRandInt() draws from that
// world's StepRandom, so a world's results depend only on its own history,
// whatever other threads do. `stepRandomCalls()` counts the draws, so a test
// proves the binding holds on the machine it runs on.
class StepRandom final
{
public:
    // Every world starts from the same state: the same world and inputs give
    // the same shuffles.
    StepRandom() = default;
    std::uint32_t next();

private:
    std::uint64_t m_state = 0x9e3779b97f4a7c15ULL;
};

// Makes `random` the source of dRandInt() on this thread while it lives.
class ScopedStepRandom final
{
public:
    explicit ScopedStepRandom(StepRandom &random);
    ~ScopedStepRandom();
    ScopedStepRandom(const ScopedStepRandom &) = delete;
    ScopedStepRandom &operator=(const ScopedStepRandom &) = delete;

private:
    StepRandom *m_previous;
};

// How many times ODE called dRandInt() on this thread while a StepRandom was
// installed.
long long stepRandomCalls();

} // namespace loco
