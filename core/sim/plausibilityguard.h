// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "odeworld.h"
#include "simconfig.h"

#include <string>

namespace loco {

// Checks a world after every step for states no real robot reaches: non-
// finite numbers, a body too fast or spinning too fast, below the ground or
// flung high, a hinge whose two anchors have come apart. A hinge that lags or
// cannot follow its target is no fault (stuck, limp and weak modules do that).
class PlausibilityGuard final
{
public:
    explicit PlausibilityGuard(const SimConfig &config) : m_config(config) {}

    // Empty when plausible, else what went wrong (names body/module and value).
    std::string check(const OdeWorld &world) const;

private:
    SimConfig m_config;
};

} // namespace loco
