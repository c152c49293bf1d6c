// SPDX-License-Identifier: GPL-3.0-or-later
#include "random.h"

#include <cmath>
#include <sstream>

namespace loco {

double Random::uniform()
{
    return double(m_engine() >> 11) * 0x1.0p-53;
}

double Random::uniform(double lo, double hi)
{
    return lo + (hi - lo) * uniform();
}

double Random::normal()
{
    for (;;) {
        const double u = 2 * uniform() - 1, v = 2 * uniform() - 1;
        const double s = u * u + v * v;
        if (s > 0 && s < 1)
            return u * std::sqrt(-2 * std::log(s) / s);
    }
}

int Random::index(int n)
{
    // Rejection keeps every index equally likely.
    const std::uint64_t range = static_cast<std::uint64_t>(n);
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
    std::uint64_t r;
    do
        r = m_engine();
    while (r >= limit);
    return static_cast<int>(r % range);
}

std::string Random::state() const
{
    std::ostringstream out;
    out << m_engine;
    return out.str();
}

bool Random::setState(const std::string &text)
{
    std::istringstream in(text);
    std::mt19937_64 engine;
    in >> engine;
    if (in.fail())
        return false;
    m_engine = engine;
    return true;
}

} // namespace loco
