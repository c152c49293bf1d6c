// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialwindow.h"

#include "clisupport.h"

#include "hardware/trialmeasurement.h"

#include <map>

namespace loco::cli {

std::optional<TrialWindow> parseTrialWindow(const QString &text, double seconds, const QString &verb)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    bool okFrom = false;
    bool okTo = false;
    const double from = parts.size() == 2 ? parts[0].toDouble(&okFrom) : 0;
    const double to = parts.size() == 2 ? parts[1].toDouble(&okTo) : 0;
    if (!okFrom || !okTo || !(from >= 0 && from < to && to <= seconds)) {
        printUsageError(verb, QStringLiteral("--window '%1': expected FROM:TO in seconds of gait, 0 <= FROM < TO <= %2")
                                  .arg(text)
                                  .arg(seconds));
        return std::nullopt;
    }
    return TrialWindow{from, to};
}

QJsonObject trialWindowJson(const TrialRecord &record, const TrialWindow &window)
{
    QJsonObject out{{QStringLiteral("from"), window.from}, {QStringLiteral("to"), window.to}};
    const auto motion = measureTrial(record.poses, record.startTime + window.from, record.startTime + window.to);
    if (!motion) {
        out.insert(QStringLiteral("error"), QString::fromStdString(motion.error().message));
        return out;
    }
    out.insert(QStringLiteral("dx"), motion->dx);
    out.insert(QStringLiteral("dy"), motion->dy);
    out.insert(QStringLiteral("dheading"), motion->dheading);
    out.insert(QStringLiteral("samples"), double(motion->samples));
    return out;
}

QJsonArray diagnosedFaultsJson(const TrialRecord &record)
{
    const auto diagnosed = [](std::uint8_t fault) {
        const auto f = static_cast<ModuleFault>(fault);
        return f == ModuleFault::Stuck || f == ModuleFault::Limp || f == ModuleFault::Weak ? f : ModuleFault::None;
    };
    QJsonArray out;
    std::map<int, ModuleFault> last;
    for (const Telemetry &t : record.telemetry) {
        for (const ModuleTelemetry &m : t.modules) {
            const ModuleFault now = diagnosed(m.fault);
            const auto it = last.find(m.moduleId);
            const ModuleFault before = it == last.end() ? ModuleFault::None : it->second;
            if (now == before)
                continue;
            last[m.moduleId] = now;
            out.append(QJsonObject{{QStringLiteral("t"), double(t.robotTimeUs) * 1e-6 - record.startTime},
                                   {QStringLiteral("module"), int(m.moduleId)},
                                   {QStringLiteral("fault"), QString::fromLatin1(moduleFaultName(now).data())}});
        }
    }
    return out;
}

} // namespace loco::cli
