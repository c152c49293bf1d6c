// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"

#include <QString>

namespace loco {

// A gait of the project with the name it is listed under.
struct NamedGait
{
    QString name;
    Gait gait;
};

} // namespace loco
