// SPDX-License-Identifier: GPL-3.0-or-later
#include "requesterror.h"

#include "qtstring.h"

namespace loco {

QString RequestError::text() const
{
    // Training messages are whole sentences that name what they concern.
    if (key.empty() || key == "failures" || key == "scenarios")
        return message;
    return qs(key) + QLatin1Char(' ') + message;
}

} // namespace loco
