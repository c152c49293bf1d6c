// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// qcustomplot.h 2.1 (Debian) uses the `signals` and `foreach` keywords that
// QT_NO_KEYWORDS takes away: lend them to that header only. Include this
// instead of <qcustomplot.h>.
#ifndef signals
#define signals Q_SIGNALS
#define LOCO_OPTIMIZER_UNDEF_SIGNALS
#endif
#ifndef foreach
#define foreach Q_FOREACH
#define LOCO_OPTIMIZER_UNDEF_FOREACH
#endif
#include <qcustomplot.h>
#ifdef LOCO_OPTIMIZER_UNDEF_SIGNALS
#undef signals
#undef LOCO_OPTIMIZER_UNDEF_SIGNALS
#endif
#ifdef LOCO_OPTIMIZER_UNDEF_FOREACH
#undef foreach
#undef LOCO_OPTIMIZER_UNDEF_FOREACH
#endif
