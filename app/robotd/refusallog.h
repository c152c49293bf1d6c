// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/robotsession.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>

namespace loco {

// The robot's log of refused frames, rate-limited: a peer's first refusal
// of a kind (message type and reason) is written in full, its repeats
// within the next window are only counted, and the count is written when
// the window ends or the peer goes ("... 240 more like it in 10.0 s"). A
// studio that keeps sending what the robot refuses (unsigned heartbeats
// five times a second) costs the log two lines per window, not hundreds.
class RefusalLog final
{
public:
    using Sink = std::function<void(const std::string &line)>;

    explicit RefusalLog(Sink sink, std::uint64_t windowUs = 10'000'000);

    void refused(const SecurityEvent &event, std::uint64_t nowUs);
    // Writes the counts of windows that have ended; call it now and then.
    void flush(std::uint64_t nowUs);
    // Writes the peer's pending counts and forgets it.
    void peerGone(int peer, std::uint64_t nowUs);

private:
    using Kind = std::tuple<int, MessageType, NackReason>; // peer, what, why
    struct Window
    {
        std::uint64_t startUs = 0;
        long long repeats = 0;     // refusals after the one written in full
        std::string who; // "peer 3 (alice@lab-pc (loco 0.1.0))"
    };

    void writeCount(const Kind &kind, const Window &window, std::uint64_t nowUs) const;

    Sink m_sink;
    std::uint64_t m_windowUs;
    std::map<Kind, Window> m_windows;
};

} // namespace loco
