// SPDX-License-Identifier: GPL-3.0-or-later
#include "posetracker.h"

#include <QHostAddress>
#include <QTcpSocket>

#include <charconv>
#include <cmath>
#include <numbers>

namespace loco {

namespace {

// A client that reads nothing must not grow the daemon's memory: beyond this
// much unsent, it is dropped (a camera would drop frames for it too).
constexpr qint64 kMaxBacklog = 256 * 1024;
// Step times are rounded to µs (1.08 s may come as 1079999 µs): a sample is
// due that much early, so the step meant for it is not skipped.
constexpr std::uint64_t kStepSlackUs = 500;

void appendNumber(std::string &line, double v, int precision)
{
    // to_chars, not printf: QCoreApplication sets the user's locale, and a
    // Czech one would write "0,25".
    char text[40];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v, std::chars_format::fixed, precision);
    line.append(text, ec == std::errc() ? end : text);
}

QHostAddress address(const QString &host)
{
    return QHostAddress(host == QLatin1String("localhost") ? QStringLiteral("127.0.0.1") : host);
}

} // namespace

PoseTracker::PoseTracker(const TrackerSettings &settings, QObject *parent)
    : QObject(parent), m_settings(settings), m_rng(settings.seed ^ 0x9e3779b97f4a7c15ULL)
{
    connect(&m_server, &QTcpServer::newConnection, this, &PoseTracker::accept);
}

Result<void> PoseTracker::start()
{
    if (m_settings.listen) {
        const QHostAddress host = address(m_settings.listen->host);
        if (host.isNull() || !m_server.listen(host, m_settings.listen->port))
            return plainError("--pose-listen " + m_settings.listen->toString().toStdString() + ": " +
                              (host.isNull() ? std::string("not a local address") : m_server.errorString().toStdString()));
    }
    if (m_settings.sendTo && address(m_settings.sendTo->host).isNull())
        return plainError("--pose-to " + m_settings.sendTo->toString().toStdString() + ": not an address");
    return success();
}

QString PoseTracker::url() const
{
    if (m_server.isListening())
        return QStringLiteral("tcp://%1:%2").arg(m_settings.listen->host).arg(m_server.serverPort());
    return m_settings.sendTo ? m_settings.sendTo->toString() : QString();
}

void PoseTracker::accept()
{
    while (QTcpSocket *socket = m_server.nextPendingConnection()) {
        connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
        // Whatever a client sends is ignored; reading it keeps buffers empty.
        connect(socket, &QTcpSocket::readyRead, socket, [socket] { socket->readAll(); });
        socket->write("# loco-robotd tracker: t x y heading (s, m, m, rad), robot time\n");
        m_clients.emplace_back(socket);
    }
}

bool PoseTracker::due(std::uint64_t us) const
{
    return us + kStepSlackUs >= m_nextUs;
}

double PoseTracker::gaussian()
{
    if (m_spare)
        return *std::exchange(m_spare, std::nullopt);
    // splitmix64 and Box-Muller: the same numbers from the same seed on
    // every platform (std::normal_distribution is not specified bit for bit).
    const auto next = [this] {
        std::uint64_t z = (m_rng += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    const double u1 = 1.0 - next(); // (0, 1]: log is finite
    const double u2 = next();
    const double r = std::sqrt(-2.0 * std::log(u1));
    m_spare = r * std::sin(2 * std::numbers::pi * u2);
    return r * std::cos(2 * std::numbers::pi * u2);
}

void PoseTracker::publish(std::uint64_t us, const PlantPose &pose)
{
    // The next sample at the next multiple of 1/rate after `us`: the
    // schedule does not drift with the step size.
    // Integer arithmetic in mHz: in doubles 1.08 s × 50 Hz can come out as
    // 53.999…, and the sample of 1.08 s would go out twice.
    const std::uint64_t milliHz = std::uint64_t(std::llround(m_settings.rateHz * 1000));
    const std::uint64_t index = (us + kStepSlackUs) * milliHz / 1000000000ULL + 1;
    m_nextUs = (index * 1000000000ULL + milliHz - 1) / milliHz;
    const double x = pose.x + m_settings.positionSd * gaussian();
    const double y = pose.y + m_settings.positionSd * gaussian();
    const double heading = std::remainder(pose.heading + m_settings.headingSd * gaussian(), 2 * std::numbers::pi);
    std::string line;
    appendNumber(line, double(us) * 1e-6, 6);
    line += ' ';
    appendNumber(line, x, 6);
    line += ' ';
    appendNumber(line, y, 6);
    line += ' ';
    appendNumber(line, heading, 6);
    line += '\n';
    const QByteArray bytes(line.data(), qsizetype(line.size()));
    std::erase_if(m_clients, [](const QPointer<QTcpSocket> &c) { return !c; });
    for (const QPointer<QTcpSocket> &c : m_clients) {
        if (c->state() != QAbstractSocket::ConnectedState)
            continue;
        if (c->bytesToWrite() > kMaxBacklog) {
            c->abort();
            continue;
        }
        c->write(bytes);
    }
    if (m_settings.sendTo)
        m_udp.writeDatagram(bytes, address(m_settings.sendTo->host), m_settings.sendTo->port);
}

} // namespace loco
