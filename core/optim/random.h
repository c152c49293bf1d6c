// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace loco {

// The optimizers' random numbers: a 64-bit Mersenne Twister with our own
// uniform and normal transforms, so a sequence depends only on the seed and
// the engine state (std:: distributions differ between library versions and
// cache values). The state serializes to text for checkpoints.
class Random final
{
public:
    explicit Random(std::uint64_t seed = 1) : m_engine(seed) {}

    double uniform();                       // [0, 1), 53 random bits
    double uniform(double lo, double hi);   // [lo, hi)
    double normal();                        // N(0, 1), Marsaglia polar, no cached value
    int index(int n);                       // uniform in 0..n-1 (n >= 1)
    bool chance(double p) { return uniform() < p; }

    std::string state() const;
    bool setState(const std::string &text);

private:
    std::mt19937_64 m_engine;
};

} // namespace loco
