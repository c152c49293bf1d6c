// SPDX-License-Identifier: GPL-3.0-or-later
#include "runscheduler.h"

// The interface has no code of its own; this file keeps one .h/.cpp per class.
