// SPDX-License-Identifier: GPL-3.0-or-later
#include "poselineparser.h"

#include <charconv>
#include <cmath>

namespace loco {

namespace {

bool blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

} // namespace

std::optional<PoseSample> PoseLineParser::parseLine(std::string_view line, std::string &why)
{
    why.clear();
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
    double values[4] = {};
    int count = 0;
    std::size_t i = 0;
    while (true) {
        while (i < line.size() && blank(line[i]))
            ++i;
        if (i == line.size())
            break;
        std::size_t end = i;
        while (end < line.size() && !blank(line[end]))
            ++end;
        const std::string_view field = line.substr(i, end - i);
        if (count == 4) {
            why = "more than 4 fields; expected 't x y heading'";
            return std::nullopt;
        }
        // from_chars: locale-independent, so a Czech desktop reads the same
        // "0.25" a bridge wrote (strtod would want "0,25").
        double v = 0;
        const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
        if (ec != std::errc() || ptr != field.data() + field.size() || !std::isfinite(v)) {
            why = "field " + std::to_string(count + 1) + " '" + std::string(field.substr(0, 32)) +
                  "' is not a finite decimal number";
            return std::nullopt;
        }
        values[count++] = v;
        i = end;
    }
    if (count == 0)
        return std::nullopt; // blank or comment
    if (count != 4) {
        why = std::to_string(count) + " field" + (count == 1 ? "" : "s") + "; expected 't x y heading'";
        return std::nullopt;
    }
    return PoseSample{values[0], values[1], values[2], values[3]};
}

void PoseLineParser::finishLine(Output &out)
{
    ++m_line;
    if (m_overlong) {
        out.problems.push_back({m_line, "line longer than " + std::to_string(kMaxLineLength) + " bytes"});
    } else {
        std::string why;
        if (auto sample = parseLine(m_pending, why))
            out.samples.push_back(*sample);
        else if (!why.empty())
            out.problems.push_back({m_line, std::move(why)});
    }
    m_pending.clear();
    m_overlong = false;
}

PoseLineParser::Output PoseLineParser::feed(std::string_view bytes)
{
    Output out;
    for (const char c : bytes) {
        if (c == '\n') {
            finishLine(out);
        } else if (!m_overlong) {
            if (m_pending.size() == kMaxLineLength) {
                m_overlong = true;
                m_pending.clear();
            } else {
                m_pending.push_back(c);
            }
        }
    }
    return out;
}

PoseLineParser::Output PoseLineParser::feedDatagram(std::string_view bytes)
{
    Output out = feed(bytes);
    if (!m_pending.empty() || m_overlong) {
        Output last;
        finishLine(last);
        out.samples.insert(out.samples.end(), last.samples.begin(), last.samples.end());
        out.problems.insert(out.problems.end(), last.problems.begin(), last.problems.end());
    }
    return out;
}

} // namespace loco
