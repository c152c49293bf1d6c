// SPDX-License-Identifier: GPL-3.0-or-later
#include "plannedrun.h"

#include <QCryptographicHash>

#include <algorithm>
#include <map>

namespace loco {

std::string slug(const std::string &text)
{
    std::string out = text;
    for (char &c : out) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.'
                        || c == '_' || c == '=' || c == '-';
        if (!ok)
            c = '_';
    }
    return out;
}

std::string canonicalCoordinates(const PlannedRun &run)
{
    std::map<std::string, std::string> coordinates{
        {"robot", run.robotName}, {"cpg", run.cpg}, {"method", run.method}, {"repeat", std::to_string(run.repeat)}};
    for (const auto &[name, value] : run.settings)
        coordinates[name] = value.text;
    std::string text;
    for (const auto &[name, value] : coordinates)
        text += name + '=' + value + '\n';
    return text;
}

std::uint64_t deriveRunSeed(std::uint64_t baseSeed, const std::string &canonical)
{
    const QByteArray digest =
        QCryptographicHash::hash(QByteArray::fromStdString(canonical), QCryptographicHash::Sha256);
    std::uint64_t h = 0;
    for (int i = 0; i < 8; ++i)
        h = (h << 8) | static_cast<unsigned char>(digest[i]);
    return (h ^ baseSeed) & ((std::uint64_t(1) << 53) - 1);
}

std::vector<PlannedRun> enumerateRuns(const ExperimentSpec &spec, const std::vector<std::string> &robotNames)
{
    // The settings grid in odometer order, the last setting changing fastest.
    std::vector<std::vector<std::pair<std::string, SettingValue>>> grid{{}};
    for (const SettingAxis &axis : spec.settings) {
        std::vector<std::vector<std::pair<std::string, SettingValue>>> next;
        for (const auto &point : grid) {
            for (const SettingValue &v : axis.values) {
                auto p = point;
                p.emplace_back(axis.name, v);
                next.push_back(std::move(p));
            }
        }
        grid = std::move(next);
    }
    const int width = std::max(2, static_cast<int>(std::to_string(spec.repeats).size()));
    std::vector<PlannedRun> runs;
    for (std::size_t r = 0; r < spec.robots.size(); ++r) {
        for (const std::string &cpg : spec.cpgs) {
            for (const std::string &method : spec.methods) {
                for (const auto &point : grid) {
                    std::string group = robotNames[r] + '-' + cpg + '-' + method;
                    for (const auto &[name, value] : point)
                        group += '-' + name + '=' + value.text;
                    group = slug(group);
                    for (int repeat = 1; repeat <= spec.repeats; ++repeat) {
                        PlannedRun run;
                        run.index = runs.size();
                        run.robot = static_cast<int>(r);
                        run.robotName = robotNames[r];
                        run.cpg = cpg;
                        run.method = method;
                        run.settings = point;
                        run.repeat = repeat;
                        run.group = group;
                        std::string number = std::to_string(repeat);
                        number.insert(0, static_cast<std::size_t>(std::max(0, width - int(number.size()))), '0');
                        run.id = group + "-rep" + number;
                        run.seed = deriveRunSeed(spec.baseSeed, canonicalCoordinates(run));
                        runs.push_back(std::move(run));
                    }
                }
            }
        }
    }
    return runs;
}

} // namespace loco
