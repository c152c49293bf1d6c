// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "transport.h"

class QSerialPort;

namespace loco {

// A serial line (a USB-UART to the robot, or a pty in tests), 8N1, no flow
// control. There is no connection to wait for: open() succeeds as soon as
// the device opens, and the protocol's hello tells whether anyone answers.
class SerialTransport final : public Transport
{
    Q_OBJECT
public:
    SerialTransport(QString device, qint32 baud, QObject *parent);

    void open(int timeoutMs) override;
    void close() override;
    bool isOpen() const override;
    void write(const QByteArray &bytes) override;
    QString peerName() const override;

private:
    QString m_device;
    qint32 m_baud;
    QSerialPort *m_port;
};

} // namespace loco
