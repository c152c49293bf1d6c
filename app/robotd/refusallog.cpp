// SPDX-License-Identifier: GPL-3.0-or-later
#include "refusallog.h"

#include <cstdio>

namespace loco {

RefusalLog::RefusalLog(Sink sink, std::uint64_t windowUs) : m_sink(std::move(sink)), m_windowUs(windowUs) {}

void RefusalLog::refused(const SecurityEvent &event, std::uint64_t nowUs)
{
    const Kind kind{event.peer, event.type, event.reason};
    auto it = m_windows.find(kind);
    if (it != m_windows.end() && nowUs - it->second.startUs < m_windowUs) {
        ++it->second.repeats;
        return;
    }
    if (it != m_windows.end()) {
        writeCount(kind, it->second, nowUs);
        m_windows.erase(it);
    }
    m_sink("refused: " + event.toString());
    const std::string who = "peer " + std::to_string(event.peer) + " (" +
                            (event.client.empty() ? std::string("no hello") : event.client) + ")";
    m_windows.emplace(kind, Window{nowUs, 0, who});
}

void RefusalLog::flush(std::uint64_t nowUs)
{
    for (auto it = m_windows.begin(); it != m_windows.end();) {
        if (nowUs - it->second.startUs < m_windowUs) {
            ++it;
            continue;
        }
        writeCount(it->first, it->second, nowUs);
        it = m_windows.erase(it); // quiet again: the next refusal is written in full
    }
}

void RefusalLog::peerGone(int peer, std::uint64_t nowUs)
{
    for (auto it = m_windows.begin(); it != m_windows.end();) {
        if (std::get<0>(it->first) != peer) {
            ++it;
            continue;
        }
        writeCount(it->first, it->second, nowUs);
        it = m_windows.erase(it);
    }
}

void RefusalLog::writeCount(const Kind &kind, const Window &window, std::uint64_t nowUs) const
{
    if (window.repeats == 0)
        return;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", double(nowUs - window.startUs) / 1e6);
    m_sink("refused: " + window.who + ": " + std::to_string(window.repeats) + " more " +
           messageTypeName(std::get<1>(kind)) + " frames like it (" + std::string(nackReasonName(std::get<2>(kind))) +
           ") in " + seconds + " s");
}

} // namespace loco
