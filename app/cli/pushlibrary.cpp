// SPDX-License-Identifier: GPL-3.0-or-later
#include "pushlibrary.h"

#include "clisupport.h"
#include "exitcode.h"

#include "boundedfile.h"
#include "hardware/librarybundle.h"

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <cstdio>

namespace loco::cli {

bool isGaitLibraryJson(const QByteArray &bytes)
{
    const QJsonDocument doc = QJsonDocument::fromJson(bytes);
    return doc.isObject() && doc.object().value(QStringLiteral("format")).toString() ==
                                 QLatin1String("locostudio-gait-library");
}

std::optional<GaitOrLibrary> loadGaitOrLibrary(const QString &path)
{
    // The gait file's limit: a library that goes to a robot must fit a
    // 1 MiB bundle, far below it.
    auto bytes = readBoundedFile(path, files::kGait);
    if (!bytes) {
        printError(bytes.error());
        return std::nullopt;
    }
    const std::string_view text(bytes->constData(), std::size_t(bytes->size()));
    GaitOrLibrary out;
    if (isGaitLibraryJson(*bytes)) {
        auto library = gaitLibraryFromJson(text, path.toStdString());
        if (!library) {
            printError(library.error());
            return std::nullopt;
        }
        out.library = std::move(*library);
        return out;
    }
    auto gait = gaitFromJson(text, path.toStdString());
    if (!gait) {
        printError(gait.error());
        return std::nullopt;
    }
    out.gait.emplace(std::move(*gait), std::move(*bytes));
    return out;
}

namespace {

// "3:stuck=0.02 → entry 4 (…)" as people read it.
void printSwitch(const GaitSwitched &g, const QString &peer)
{
    std::printf("%s switched at robot time %.3f s: diagnosed %s, plays %s%s: %s\n", qPrintable(peer),
                double(g.robotTimeUs) * 1e-6, g.scenario.empty() ? "healthy" : g.scenario.c_str(),
                std::string(switchChoiceName(g.choice)).c_str(),
                g.choice == SwitchChoice::Entry ? (" " + std::to_string(g.entryIndex)).c_str() : "", g.note.c_str());
    std::fflush(stdout);
}

} // namespace

int pushLibraryCommand(LinkCommand &link, const QString &path, const GaitLibrary &library,
                       const LibraryPushOptions &options)
{
    for (std::size_t i = 0; i < library.entries.size(); ++i)
        if (library.entries[i].gait.kind != CpgKind::Sine) {
            printUsageError(link.verb(), QStringLiteral("%1: entry %2 is a %3 CPG; a robot switches among sine "
                                                        "oscillators on board only")
                                             .arg(path)
                                             .arg(i)
                                             .arg(QString::fromStdString(std::string(cpgKindName(library.entries[i].gait.kind)))));
            return BadInput;
        }
    RobotClient &client = link.client();
    QElapsedTimer uploadClock;
    QTimer runTimer;
    runTimer.setSingleShot(true);
    bool stopping = false;
    int switches = 0;

    QObject::connect(&client, &RobotClient::uploadFinished, &client, [&](const QString &hash) {
        std::printf("pushed library %s (%zu entries%s, sha256 %s, %s) to %s in %.1f ms; the robot verified and "
                    "committed it\n",
                    qPrintable(path), library.entries.size(), library.robust ? " and a robust gait" : "",
                    qPrintable(hash), client.isSigning() ? "signed" : "unsigned", qPrintable(client.peerName()),
                    double(uploadClock.nsecsElapsed()) * 1e-6);
        std::fflush(stdout);
        client.setAdaptation(options.adapt);
    });
    QObject::connect(&client, &RobotClient::uploadFailed, &client, [&](const QString &message, bool refused) {
        link.fail(QStringLiteral("upload of %1 failed: %2").arg(path, message), refused ? BadInput : RuntimeFailure);
    });
    QObject::connect(&client, &RobotClient::gaitSwitched, &client, [&](const GaitSwitched &g) {
        ++switches;
        printSwitch(g, client.peerName());
    });
    QObject::connect(&client, &RobotClient::telemetryReceived, &client, [&](const Telemetry &t) {
        if (!stopping && RobotState(t.state) == RobotState::EStopped)
            link.fail(QStringLiteral("%1: emergency stop active; the library run was aborted").arg(client.peerName()),
                      RuntimeFailure);
    });
    QObject::connect(&client, &RobotClient::commandAcked, &client, [&](MessageType type) {
        if (type == MessageType::SetAdaptation) {
            std::printf("adaptation %s at %s\n", options.adapt ? "on" : "off", qPrintable(client.peerName()));
            if (!options.start) {
                link.finish(Success);
                return;
            }
            client.requestTelemetry(10); // gait-switched goes to telemetry subscribers
            client.start(StartMode::Oscillators, 200, 0, options.detach);
        } else if (type == MessageType::Start) {
            link.disarmDeadline();
            if (options.detach) {
                std::printf("started on %s (on-board oscillators, detached): it walks on without this studio until "
                            "stopped (loco stop --to %s)\n",
                            qPrintable(client.peerName()), qPrintable(client.peerName()));
                std::fflush(stdout);
                link.finish(Success);
                return;
            }
            std::printf("started on %s (on-board oscillators) for %.3g s\n", qPrintable(client.peerName()),
                        options.seconds);
            std::fflush(stdout);
            runTimer.start(static_cast<int>(options.seconds * 1000) + 200);
        } else if (type == MessageType::Stop && stopping) {
            std::printf("stopped: %s acknowledged the stop; %d gait switches seen\n", qPrintable(client.peerName()),
                        switches);
            link.finish(Success);
        }
    });
    QObject::connect(&client, &RobotClient::commandNacked, &client,
                     [&](MessageType type, NackReason, const QString &message) {
                         if (type == MessageType::TelemetryRequest)
                             return;
                         link.fail(QStringLiteral("%1 refused %2: %3")
                                       .arg(client.peerName(), QLatin1String(messageTypeName(type)), message),
                                   RuntimeFailure);
                     });
    QObject::connect(&runTimer, &QTimer::timeout, &client, [&] {
        stopping = true;
        client.stop();
    });
    return link.run([&] {
        if (client.hello().organismHash != library.organismHash)
            std::fprintf(stderr, "loco %s: warning: %s is for organism %s, %s is %s %s; the robot will refuse it\n",
                         qPrintable(link.verb()), qPrintable(path), library.organismHash.substr(0, 12).c_str(),
                         qPrintable(client.peerName()), client.hello().organismName.c_str(),
                         client.hello().organismHash.substr(0, 12).c_str());
        uploadClock.start();
        client.pushLibrary(library);
    });
}

} // namespace loco::cli
