// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment/analysiscsv.h"

#include <array>
#include <charconv>
#include <climits>
#include <cmath>

namespace loco::analysis {

std::string csvField(const std::string &text)
{
    if (text.find_first_of(",\"\n\r") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string csvNumber(double value)
{
    if (std::isnan(value))
        return "";
    if (value == 0)
        return "0";
    // 12 significant digits: exact enough for any reader, without the
    // 0.15000000000000002 noise of round-trip form.
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, 12);
    return std::string(buffer.data(), result.ptr);
}

std::pair<int, std::string> listOrder(const std::vector<std::string> &list, const std::string &value)
{
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (list[i] == value)
            return {static_cast<int>(i), value};
    }
    return {INT_MAX, value};
}

std::pair<int, std::string> robotOrder(const AnalysisStudy &study, const AnalysisRun &run)
{
    for (std::size_t i = 0; i < study.robots.size(); ++i) {
        const std::string &robot = study.robots[i];
        const std::size_t slash = robot.find_last_of('/');
        std::string base = slash == std::string::npos ? robot : robot.substr(slash + 1);
        if (base.size() > 5 && base.compare(base.size() - 5, 5, ".grid") == 0)
            base.resize(base.size() - 5);
        if (robot == run.robot || base == run.robotName)
            return {static_cast<int>(i), run.robotName};
    }
    return {INT_MAX, run.robotName};
}

std::pair<int, std::string> settingOrder(const AnalysisStudy &study, const std::string &name, const SweptValue &value)
{
    const int order = study.settingOrder(name, value);
    return {order < 0 ? INT_MAX : order, value.text};
}

std::string settingsText(const AnalysisRun &run, const std::vector<std::string> &names)
{
    std::string text;
    for (const std::string &name : names)
        text += (text.empty() ? "" : " ") + name + "=" + run.setting(name).text;
    return text;
}

std::vector<std::string> variedSettings(const AnalysisStudy &study)
{
    std::vector<std::string> names;
    for (const auto &[name, values] : study.settings) {
        if (values.size() > 1)
            names.push_back(name);
    }
    return names;
}

std::string slug(const std::string &text)
{
    std::string result;
    for (char c : text) {
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.'
                          || c == '_' || c == '=' || c == '-';
        if (safe)
            result += c;
        else if (result.empty() || result.back() != '-')
            result += '-';
    }
    while (!result.empty() && result.back() == '-')
        result.pop_back();
    return result.empty() ? std::string("study") : result;
}

} // namespace loco::analysis
