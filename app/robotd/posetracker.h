// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/poseurl.h"
#include "result.h"
#include "sim/robotplant.h"

#include <QObject>
#include <QPointer>
#include <QTcpServer>
#include <QUdpSocket>

#include <cstdint>
#include <optional>
#include <vector>

class QTcpSocket;

namespace loco {

// What the emulated overhead camera does (docs/pose-source.md).
struct TrackerSettings
{
    std::optional<PoseUrl> listen;  // tcp: serve the stream to whoever connects
    std::optional<PoseUrl> sendTo;  // udp: one datagram per sample
    double rateHz = 50;
    double positionSd = 0.002;      // m
    double headingSd = 0.3 * 3.14159265358979323846 / 180; // rad
    std::uint64_t seed = 1;
};

// loco-robotd's tracker: the plant's true pose, with camera-like noise, as
// pose lines stamped in robot time. Never read by the robot's control; the
// emulator hands it the pose after the physics step whose time reaches
// each sample instant, so stamps are exact whatever the timer does.
class PoseTracker final : public QObject
{
    Q_OBJECT
public:
    explicit PoseTracker(const TrackerSettings &settings, QObject *parent = nullptr);

    Result<void> start();
    // "tcp://127.0.0.1:7701" (the bound port), or the UDP target, for the start-up line.
    QString url() const;
    // Whether a sample is due at robot time `us`.
    bool due(std::uint64_t us) const;
    // Publishes the pose of robot time `us` and schedules the next sample.
    void publish(std::uint64_t us, const PlantPose &pose);

private:
    double gaussian();
    void accept();

    TrackerSettings m_settings;
    QTcpServer m_server;
    std::vector<QPointer<QTcpSocket>> m_clients;
    QUdpSocket m_udp;
    std::uint64_t m_nextUs = 0;
    std::uint64_t m_rng;
    std::optional<double> m_spare; // Box-Muller gives two normals at a time
};

} // namespace loco
