// SPDX-License-Identifier: GPL-3.0-or-later
#include "progressbar.h"

#include <algorithm>
#include <string>
#include <unistd.h>

namespace loco::cli {

ProgressBar::ProgressBar(std::FILE *stream) : m_stream(stream), m_enabled(isatty(fileno(stream)) != 0) {}

void ProgressBar::show(const ProgressRecord &r, int totalIterations, long long totalEvaluations)
{
    if (!m_enabled)
        return;
    double done = 0;
    if (totalIterations > 0)
        done = double(r.iteration) / totalIterations;
    else if (totalEvaluations > 0)
        done = double(r.trueEvaluations) / double(totalEvaluations);
    constexpr int kWidth = 24;
    const int filled = std::clamp(static_cast<int>(done * kWidth), 0, kWidth);
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#')
                            + std::string(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(m_stream, "\r[%s] %3.0f%%  iteration %d  evaluations %lld (+%lld estimated)  best %.5f  eta %.0fs   ",
                 bar.c_str(), done * 100, r.iteration, r.trueEvaluations, r.estimatedEvaluations, r.bestFitness,
                 r.remainingSeconds);
    std::fflush(m_stream);
    m_shown = true;
}

void ProgressBar::finish()
{
    if (m_enabled && m_shown)
        std::fputc('\n', m_stream);
    m_shown = false;
}

} // namespace loco::cli
