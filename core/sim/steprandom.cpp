// SPDX-License-Identifier: GPL-3.0-or-later
#include "steprandom.h"

namespace loco {

namespace {

thread_local StepRandom *t_current = nullptr;
thread_local long long t_calls = 0;

} // namespace

std::uint32_t StepRandom::next()
{
    // splitmix64: fast, and every state gives a well-mixed output.
    std::uint64_t z = (m_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<std::uint32_t>((z ^ (z >> 31)) >> 32);
}

ScopedStepRandom::ScopedStepRandom(StepRandom &random) : m_previous(t_current)
{
    t_current = &random;
}

ScopedStepRandom::~ScopedStepRandom()
{
    t_current = m_previous;
}

long long stepRandomCalls()
{
    return t_calls;
}

} // namespace loco

// ODE's declaration (ode/misc.h): a uniform integer in [0, n). Outside a
// world's step (no StepRandom installed) a thread-local generator answers, so
// the function stays deterministic per thread for any other caller.
extern "C" int dRandInt(int n)
{
    thread_local loco::StepRandom fallback;
    loco::StepRandom &random = loco::t_current ? *loco::t_current : fallback;
    if (loco::t_current)
        ++loco::t_calls;
    if (n <= 1)
        return 0;
    // Multiply-shift maps 32 random bits onto [0, n) without a division.
    return static_cast<int>((static_cast<std::uint64_t>(random.next()) * static_cast<std::uint64_t>(n)) >> 32);
}
