// SPDX-License-Identifier: GPL-3.0-or-later
#include "threadpriority.h"

#include <sys/resource.h>
#include <unistd.h>

namespace loco {

bool lowerThisThreadPriority()
{
    // On Linux a nice value belongs to a thread (its tid), not the process.
    return setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 19) == 0;
}

} // namespace loco
