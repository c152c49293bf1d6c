// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "posesample.h"
#include "result.h"

#include <QObject>
#include <QString>

#include <memory>

namespace loco {

// Where the studio learns where the robot really is: an overhead camera or
// motion-capture bridge speaking the pose line protocol (docs/pose-source.md),
// or loco-robotd's emulated tracker. Never blocks; reports through signals.
class PoseSource : public QObject
{
    Q_OBJECT
public:
    using QObject::QObject;
    ~PoseSource() override = default;

    virtual void open() = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    // "tcp://127.0.0.1:7701": whom errors are about.
    virtual QString url() const = 0;
    // Lines refused so far (only the first one of a peer is reported).
    virtual int malformedLines() const = 0;

Q_SIGNALS:
    void opened();
    void poseReceived(const loco::PoseSample &pose);
    void errorOccurred(const QString &message);
};

// A source for tcp://HOST:PORT (connects and reads lines) or
// udp://HOST:PORT (binds HOST:PORT and reads datagrams); an error naming
// the text when it is neither.
Result<std::unique_ptr<PoseSource>> makePoseSource(const QString &url);

} // namespace loco
