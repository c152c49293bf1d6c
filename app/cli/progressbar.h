// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/progressrecord.h"

#include <cstdio>

namespace loco::cli {

// One self-overwriting status line on a terminal; silent elsewhere.
class ProgressBar final
{
public:
    explicit ProgressBar(std::FILE *stream);
    void show(const ProgressRecord &record, int totalIterations, long long totalEvaluations);
    void finish();

private:
    std::FILE *m_stream;
    bool m_enabled;
    bool m_shown = false;
};

} // namespace loco::cli
