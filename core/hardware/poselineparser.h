// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "posesample.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

// A line of the pose protocol that could not be read.
struct PoseLineProblem
{
    std::size_t line = 0; // 1-based, counted over everything this parser was fed
    std::string message;
};

// The pose line protocol (docs/pose-source.md): "t x y heading" per line,
// ASCII decimals separated by blanks, '\n' terminated, '#' starts a comment.
// Plain C++ so a test can feed it any bytes; the sockets around it are
// PoseSource's. A line longer than kMaxLineLength is skipped whole, so a
// peer that never sends '\n' costs at most that much memory.
class PoseLineParser final
{
public:
    static constexpr std::size_t kMaxLineLength = 256;

    struct Output
    {
        std::vector<PoseSample> samples;
        std::vector<PoseLineProblem> problems;
    };

    // Bytes of a stream: complete lines are parsed, a partial one waits for the rest.
    Output feed(std::string_view bytes);
    // A datagram is whole: its last line needs no '\n'.
    Output feedDatagram(std::string_view bytes);

    // One line without its '\n': a sample, nothing for a blank or comment
    // line, or why it is malformed in `why`.
    static std::optional<PoseSample> parseLine(std::string_view line, std::string &why);

    std::size_t lines() const { return m_line; }

private:
    void finishLine(Output &out);

    std::string m_pending;
    bool m_overlong = false;
    std::size_t m_line = 0;
};

} // namespace loco
