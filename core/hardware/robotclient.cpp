// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotclient.h"

#include "librarybundle.h"

#include "linkguard.h"
#include "transport.h"
#include "uploadassembler.h"

#include <QRandomGenerator>
#include <QSysInfo>

#include <algorithm>

namespace loco {

namespace {

QByteArray toBytes(const Frame &frame)
{
    const std::vector<std::uint8_t> bytes = encodeFrame(frame);
    return QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size()));
}

// Who this studio is, as a robot names its controller: user@host (loco VERSION).
std::string clientId()
{
    const QString user = qEnvironmentVariable("USER", QStringLiteral("user"));
    return QStringLiteral("%1@%2 (loco %3)").arg(user, QSysInfo::machineHostName(), QStringLiteral(LOCO_VERSION)).toStdString();
}

// Upload nacks a fresh upload may cure (the robot lost our partial upload).
bool uploadRetryable(NackReason r)
{
    return r == NackReason::NotUploading || r == NackReason::BadOffset || r == NackReason::Incomplete ||
           r == NackReason::HashMismatch;
}

} // namespace

RobotClient::RobotClient(QObject *parent) : QObject(parent)
{
    m_clientClock.start();
    m_commandTimer.setSingleShot(true);
    connect(&m_commandTimer, &QTimer::timeout, this, &RobotClient::onTimeout);
    connect(&m_heartbeatTimer, &QTimer::timeout, this, [this] {
        if (m_ready && m_heartbeats && robotTakesCommands())
            sendNow(encodeMessage(Heartbeat{std::uint64_t(m_clientClock.nsecsElapsed() / 1000)}, m_seq++));
    });
    m_estopTimer.setSingleShot(true);
    connect(&m_estopTimer, &QTimer::timeout, this, [this] {
        if (m_estopAttempts < m_options.commandAttempts)
            sendEmergencyCopies();
        else
            Q_EMIT errorOccurred(QStringLiteral("no answer from %1 to emergency-stop after %2 attempts")
                                     .arg(peerName())
                                     .arg(m_estopAttempts));
    });
    m_backoffTimer.setSingleShot(true);
    connect(&m_backoffTimer, &QTimer::timeout, this, &RobotClient::openLink);
}

RobotClient::~RobotClient() = default;

QString RobotClient::peerName() const
{
    return m_transport ? m_transport->peerName() : m_url.toString();
}

std::uint64_t RobotClient::robotTimeUs() const
{
    return m_robotTimeBase + (m_robotClock.isValid() ? std::uint64_t(m_robotClock.nsecsElapsed() / 1000) : 0);
}

void RobotClient::noteRobotTime(std::uint64_t us)
{
    m_robotTimeBase = us;
    m_robotClock.restart();
}

void RobotClient::connectTo(const LinkUrl &url)
{
    m_url = url;
    m_wanted = true;
    m_connectAttempt = 0;
    openLink();
}

void RobotClient::disconnectFromRobot()
{
    const bool wasLinked = m_wanted || m_ready;
    m_wanted = false;
    m_ready = false;
    m_commandTimer.stop();
    m_heartbeatTimer.stop();
    m_backoffTimer.stop();
    m_estopTimer.stop();
    if (m_transport)
        m_transport->close();
    // Nothing queued for this robot may reach the next one: the transport's
    // close reports nothing, so the client ends its own state here.
    if (m_uploading)
        failUpload(QStringLiteral("%1: disconnected").arg(peerName()));
    m_queue.clear();
    if (wasLinked)
        Q_EMIT disconnected();
}

void RobotClient::openLink()
{
    if (!m_wanted)
        return;
    if (m_transport)
        m_transport->deleteLater();
    m_transport = Transport::create(m_url, this);
    connect(m_transport, &Transport::opened, this, &RobotClient::onOpened);
    connect(m_transport, &Transport::closed, this, &RobotClient::onClosed);
    connect(m_transport, &Transport::failed, this, &RobotClient::onFailed);
    connect(m_transport, &Transport::received, this, &RobotClient::onBytes);
    m_transport->open(m_options.connectTimeoutMs);
}

void RobotClient::onOpened()
{
    m_decoder.reset();
    // Every queued command goes again on the new link; a hello comes first.
    m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(),
                                 [](const Pending &p) { return p.frame.type == std::uint8_t(MessageType::HelloRequest); }),
                  m_queue.end());
    for (Pending &p : m_queue) {
        p.sent = false;
        p.attempts = 0;
    }
    Pending hello;
    hello.frame = encodeMessage(HelloRequest{QRandomGenerator::global()->generate(), clientId()}, 0);
    m_queue.push_front(std::move(hello));
    m_commandTimer.stop();
    pump();
}

void RobotClient::onClosed(const QString &reason)
{
    const bool wasReady = m_ready;
    m_ready = false;
    m_commandTimer.stop();
    m_heartbeatTimer.stop();
    if (m_wanted && m_options.reconnect && wasReady) {
        ++m_reconnections;
        // The robot drops a partial upload with the link: start it over.
        if (m_uploading)
            m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(), [](const Pending &p) { return p.upload; }),
                          m_queue.end());
        m_connectAttempt = 0;
        Q_EMIT reconnecting(QStringLiteral("%1: %2").arg(peerName(), reason), m_reconnections);
        m_backoffTimer.start(100);
        return;
    }
    m_wanted = false;
    Q_EMIT errorOccurred(QStringLiteral("%1: %2").arg(peerName(), reason));
    if (m_uploading)
        failUpload(QStringLiteral("link lost"));
    m_queue.clear();
    Q_EMIT disconnected();
}

void RobotClient::onFailed(const QString &reason)
{
    m_ready = false;
    if (m_wanted && m_connectAttempt + 1 < m_options.connectAttempts) {
        ++m_connectAttempt;
        const int backoff = std::min(2000, 200 << (m_connectAttempt - 1));
        Q_EMIT reconnecting(QStringLiteral("%1: %2").arg(peerName(), reason), m_connectAttempt);
        m_backoffTimer.start(backoff);
        return;
    }
    m_wanted = false;
    Q_EMIT errorOccurred(QStringLiteral("cannot connect to %1: %2 (%3 attempts)")
                             .arg(peerName(), reason)
                             .arg(m_connectAttempt + 1));
    if (m_uploading)
        failUpload(QStringLiteral("no link"));
    m_queue.clear();
    Q_EMIT disconnected();
}

void RobotClient::onBytes(const QByteArray &bytes)
{
    const auto events = m_decoder.feed(
        std::span(reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size())));
    for (const DecodeEvent &e : events) {
        if (e.ok)
            onFrame(e.frame);
        // A damaged frame from the robot is simply lost: requests time out
        // and go again, telemetry comes again.
        if (!m_transport)
            return;
    }
}

void RobotClient::onFrame(const Frame &frame)
{
    if (frame.version == protocol::kOldVersion) {
        // A robot of protocol 1 cannot check signatures, and would not read ours.
        m_wanted = false;
        m_queue.clear();
        Q_EMIT errorOccurred(QStringLiteral("%1 is a protocol 1 peer: pairing required; it speaks protocol 1 "
                                            "without signed frames (update its firmware)")
                                 .arg(peerName()));
        disconnectFromRobot();
        return;
    }
    Pending *head = !m_queue.empty() && m_queue.front().sent ? &m_queue.front() : nullptr;
    switch (frame.messageType()) {
    case MessageType::Hello: {
        auto h = decodeHello(frame);
        if (!h || !head || head->frame.type != std::uint8_t(MessageType::HelloRequest) ||
            h->inReplyTo != head->frame.seq)
            return;
        m_hello = std::move(*h);
        // A new session: its own nonce, counters from the start.
        m_counter = 0;
        m_leaseRefused = false;
        m_key.reset();
        if (m_hello.signaturesRequired)
            m_key = m_explicitKey ? m_explicitKey : m_store.key(m_hello.robotId);
        noteRobotTime(m_hello.robotTimeUs);
        m_ready = true;
        m_connectAttempt = 0;
        m_heartbeatTimer.start(m_options.heartbeatMs);
        m_commandTimer.stop();
        m_queue.pop_front();
        const bool interrupted =
            m_uploading && std::none_of(m_queue.begin(), m_queue.end(), [](const Pending &p) { return p.upload; });
        if (m_uploading && m_library && !(interrupted && ++m_uploadAttempt >= m_options.uploadAttempts)) {
            // Signed with this session's key, which only the hello made known.
            m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(),
                                         [](const Pending &p) { return p.upload && !p.sent; }),
                          m_queue.end());
            setUploadBytes(encodeLibraryBundle(*m_library, m_key));
            queueUpload(true);
        } else if (m_uploading && m_library) {
            failUpload(QStringLiteral("gave up after %1 interrupted uploads").arg(m_uploadAttempt));
        } else if (interrupted) {
            if (++m_uploadAttempt >= m_options.uploadAttempts)
                failUpload(QStringLiteral("gave up after %1 interrupted uploads").arg(m_uploadAttempt));
            else
                queueUpload(true);
        }
        Q_EMIT helloReceived(m_hello);
        Q_EMIT connected();
        pump();
        return;
    }
    case MessageType::Telemetry:
        if (auto t = decodeTelemetry(frame)) {
            noteRobotTime(t->robotTimeUs);
            Q_EMIT telemetryReceived(*t);
        }
        return;
    case MessageType::GaitSwitched:
        if (auto g = decodeGaitSwitched(frame)) {
            noteRobotTime(g->robotTimeUs);
            Q_EMIT gaitSwitched(*g);
        }
        return;
    case MessageType::Diagnosis:
        if (auto d = decodeDiagnosis(frame)) {
            noteRobotTime(d->robotTimeUs);
            Q_EMIT diagnosisReceived(*d);
        }
        return;
    case MessageType::Ack: {
        const auto a = decodeAck(frame);
        if (a && std::find(m_estopSeqs.begin(), m_estopSeqs.end(), a->inReplyTo) != m_estopSeqs.end()) {
            m_estopSeqs.clear();
            m_estopTimer.stop();
            Q_EMIT emergencyStopAcked();
            return;
        }
        if (a && head && a->inReplyTo == head->frame.seq && head->frame.type != std::uint8_t(MessageType::HelloRequest))
            finishHead(true, NackReason::Malformed, {});
        return;
    }
    case MessageType::Nack: {
        const auto n = decodeNack(frame);
        if (n && (!head || n->inReplyTo != head->frame.seq) &&
            (n->reason == NackReason::BadSignature || n->reason == NackReason::SignatureRequired)) {
            // A heartbeat refused: the key we hold is not the robot's (a
            // stale pairing). Sending more would only fill the robot's log.
            m_leaseRefused = true;
            return;
        }
        if (!n || !head || n->inReplyTo != head->frame.seq)
            return;
        if (n->reason == NackReason::CorruptFrame) {
            // The robot saw our frame damaged: resend now, not at the timeout.
            if (head->attempts < m_options.commandAttempts)
                transmit(*head);
            return;
        }
        finishHead(false, n->reason, QString::fromStdString(n->message));
        return;
    }
    default:
        return;
    }
}

void RobotClient::pump()
{
    if (m_queue.empty() || !m_transport || !m_transport->isOpen())
        return;
    Pending &head = m_queue.front();
    const bool isHello = head.frame.type == std::uint8_t(MessageType::HelloRequest);
    if (!m_ready && !isHello)
        return;
    if (!head.sent)
        transmit(head);
}

void RobotClient::transmit(Pending &p)
{
    if (!p.sent) {
        p.frame.seq = m_seq++;
        if (p.frame.type == std::uint8_t(MessageType::Start) && p.startDelayMs >= 0) {
            // Fix the start time now, in the robot's clock.
            auto s = decodeStart(p.frame);
            if (s) {
                s->startTimeUs = p.startDelayMs > 0 ? robotTimeUs() + std::uint64_t(p.startDelayMs) * 1000 : 0;
                p.frame = encodeMessage(*s, p.frame.seq);
            }
        }
        p.sent = true;
    } else {
        ++m_retransmissions;
    }
    // Each transmission with a new counter: heartbeats sent since the first
    // may have raised the robot's last counter if that first copy was lost.
    // The sequence number stays, so a copy the robot did act on gets its
    // first answer again.
    p.frame.isSigned = false;
    signIfNeeded(p.frame);
    ++p.attempts;
    sendNow(p.frame);
    m_commandTimer.start(m_options.commandTimeoutMs);
}

void RobotClient::onTimeout()
{
    if (m_queue.empty() || !m_queue.front().sent)
        return;
    Pending &head = m_queue.front();
    if (head.attempts < m_options.commandAttempts) {
        transmit(head);
        return;
    }
    const auto type = static_cast<MessageType>(head.frame.type);
    const QString message = QStringLiteral("no answer from %1 to %2 after %3 attempts")
                                .arg(peerName(), QLatin1String(messageTypeName(type)))
                                .arg(head.attempts);
    if (type == MessageType::HelloRequest) {
        m_queue.pop_front();
        m_wanted = false;
        Q_EMIT errorOccurred(message);
        if (m_uploading)
            failUpload(QStringLiteral("no link"));
        m_queue.clear();
        if (m_transport)
            m_transport->close();
        Q_EMIT disconnected();
        return;
    }
    finishHead(false, NackReason::Malformed, message);
}

void RobotClient::finishHead(bool ok, NackReason reason, const QString &message)
{
    m_commandTimer.stop();
    const Pending head = std::move(m_queue.front());
    m_queue.pop_front();
    const auto type = static_cast<MessageType>(head.frame.type);
    if (type == MessageType::AuthCheck && !ok && m_keyBeforePairing) {
        // A wrong pairing code leaves the key the link had.
        m_explicitKey = m_keyBeforePairing->explicitKey;
        m_key = m_keyBeforePairing->key;
    }
    if (type == MessageType::AuthCheck)
        m_keyBeforePairing.reset();
    if (type == MessageType::AuthCheck && ok)
        m_leaseRefused = false; // the key holds now
    if (head.upload) {
        if (!ok) {
            const bool timedOut = message.startsWith(QLatin1String("no answer"));
            if (!timedOut && uploadRetryable(reason) && m_uploadAttempt + 1 < m_options.uploadAttempts) {
                ++m_uploadAttempt;
                m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(), [](const Pending &p) { return p.upload; }),
                              m_queue.end());
                queueUpload(true);
            } else {
                failUpload(timedOut ? message
                                    : QStringLiteral("%1 refused %2: %3")
                                          .arg(peerName(), QLatin1String(messageTypeName(type)), message),
                           reason == NackReason::OrganismMismatch || reason == NackReason::BadGait);
            }
        } else {
            Q_EMIT uploadProgress(head.uploadDone, m_gait.size());
            if (type == MessageType::UploadCommit) {
                m_uploading = false;
                // The robot holds it now: hello() says so until the next hello.
                m_hello.gaitHash = toHex(m_gaitSha);
                Q_EMIT uploadFinished(QString::fromStdString(toHex(m_gaitSha)));
            }
        }
    } else if (ok) {
        Q_EMIT commandAcked(type);
    } else {
        Q_EMIT commandNacked(type, reason, message);
    }
    pump();
}

void RobotClient::queueUpload(bool first)
{
    std::deque<Pending> parts;
    Pending begin;
    begin.upload = true;
    begin.frame = encodeMessage(UploadBegin{static_cast<std::uint32_t>(m_gait.size()), m_gaitSha}, 0);
    parts.push_back(std::move(begin));
    const qsizetype chunk = std::clamp<qsizetype>(m_options.chunkSize, 64, qsizetype(protocol::kMaxChunk));
    for (qsizetype off = 0; off < m_gait.size(); off += chunk) {
        const qsizetype n = std::min(chunk, m_gait.size() - off);
        UploadChunk c;
        c.offset = static_cast<std::uint32_t>(off);
        c.data.assign(m_gait.constData() + off, m_gait.constData() + off + n);
        Pending p;
        p.upload = true;
        p.uploadDone = off + n;
        p.frame = encodeMessage(c, 0);
        parts.push_back(std::move(p));
    }
    Pending commit;
    commit.upload = true;
    commit.uploadDone = m_gait.size();
    commit.frame = encodeMessage(UploadCommit{m_gaitSha}, 0);
    parts.push_back(std::move(commit));
    // A restarted upload goes first, where the interrupted one stood.
    if (!first)
        m_queue.insert(m_queue.end(), parts.begin(), parts.end());
    else
        m_queue.insert(m_queue.begin() + (!m_queue.empty() && m_queue.front().sent ? 1 : 0), parts.begin(),
                       parts.end());
    pump();
}

void RobotClient::setUploadBytes(std::span<const std::uint8_t> bytes)
{
    m_gait = QByteArray(reinterpret_cast<const char *>(bytes.data()), qsizetype(bytes.size()));
    m_gaitSha = sha256Of(bytes);
}

void RobotClient::pushLibrary(const GaitLibrary &library)
{
    m_library = library;
    setUploadBytes(encodeLibraryBundle(library, m_key)); // re-signed at each hello
    m_uploadAttempt = 0;
    m_uploading = true;
    m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(), [](const Pending &p) { return p.upload && !p.sent; }),
                  m_queue.end());
    queueUpload(false);
}

void RobotClient::setAdaptation(bool on)
{
    Pending p;
    p.frame = encodeMessage(SetAdaptation{on}, 0);
    m_queue.push_back(std::move(p));
    pump();
}

void RobotClient::uploadGait(const QByteArray &gaitJson)
{
    m_library.reset();
    m_gait = gaitJson;
    m_gaitSha = sha256Of(std::span(reinterpret_cast<const std::uint8_t *>(m_gait.constData()),
                                   static_cast<std::size_t>(m_gait.size())));
    m_uploadAttempt = 0;
    m_uploading = true;
    m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(), [](const Pending &p) { return p.upload && !p.sent; }),
                  m_queue.end());
    queueUpload(false); // behind whatever is queued
}

void RobotClient::failUpload(const QString &message, bool refused)
{
    m_uploading = false;
    m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(), [](const Pending &p) { return p.upload; }),
                  m_queue.end());
    Q_EMIT uploadFailed(message, refused);
}

void RobotClient::start(StartMode mode, int delayMs, int streamPeriodUs, bool detached)
{
    Pending p;
    p.frame = encodeMessage(Start{mode, 0, static_cast<std::uint32_t>(std::max(0, streamPeriodUs)), detached}, 0);
    p.startDelayMs = std::max(0, delayMs);
    m_queue.push_back(std::move(p));
    m_streamSeq = 0;
    pump();
}

void RobotClient::setFailed(const SetFailed &modules)
{
    Pending p;
    p.frame = encodeMessage(modules, 0);
    m_queue.push_back(std::move(p));
    pump();
}

void RobotClient::requestTelemetry(int rateHz)
{
    Pending p;
    p.frame = encodeMessage(TelemetryRequest{static_cast<std::uint16_t>(std::clamp(rateHz, 0, 100))}, 0);
    m_queue.push_back(std::move(p));
    pump();
}

void RobotClient::requestReset()
{
    Pending p;
    p.frame = encodeEmpty(MessageType::ResetRequest, 0);
    m_queue.push_back(std::move(p));
    pump();
}

void RobotClient::stop()
{
    m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(),
                                 [](const Pending &p) {
                                     return !p.sent && p.frame.type == std::uint8_t(MessageType::Start);
                                 }),
                  m_queue.end());
    Pending p;
    p.frame = encodeEmpty(MessageType::Stop, 0);
    const bool inFlight = !m_queue.empty() && m_queue.front().sent;
    m_queue.insert(m_queue.begin() + (inFlight ? 1 : 0), std::move(p));
    pump();
}

void RobotClient::emergencyStop()
{
    // No queue, no waiting for acks: three copies straight away, so one lost
    // frame does not matter. Everything queued is dropped, so nothing
    // restarts the robot behind the stop.
    m_estopAttempts = 0;
    sendEmergencyCopies();
    if (m_uploading)
        failUpload(QStringLiteral("cancelled by emergency stop"));
    const bool hello = !m_queue.empty() && m_queue.front().frame.type == std::uint8_t(MessageType::HelloRequest);
    m_queue.erase(m_queue.begin() + (hello ? 1 : 0), m_queue.end());
    if (!hello)
        m_commandTimer.stop();
}

void RobotClient::sendEmergencyCopies()
{
    ++m_estopAttempts;
    for (int i = 0; i < 3; ++i) {
        m_estopSeqs.push_back(m_seq);
        sendNow(encodeEmpty(MessageType::EmergencyStop, m_seq++));
    }
    m_estopTimer.start(m_options.commandTimeoutMs);
}

void RobotClient::sendSetpoints(std::span<const double> targets)
{
    if (!m_ready || !robotTakesCommands())
        return;
    Setpoints s;
    s.streamSeq = ++m_streamSeq;
    for (const double t : targets)
        s.targets.push_back(static_cast<float>(t));
    sendNow(encodeMessage(s, m_seq++));
}

void RobotClient::signIfNeeded(Frame &frame)
{
    if (m_key && !frame.isSigned && LinkGuard::needsSignature(frame.messageType()))
        m_key->sign(frame, m_hello.sessionNonce, ++m_counter);
}

void RobotClient::sendNow(Frame frame)
{
    signIfNeeded(frame); // heartbeats and setpoints; requests were signed in transmit()
    if (m_transport && m_transport->isOpen())
        m_transport->write(toBytes(frame));
}

bool RobotClient::robotTakesCommands() const
{
    if (!m_hello.signaturesRequired)
        return true;
    if (m_leaseRefused)
        return false;
    // A first pairing being checked: its key is only a guess until the robot acks it.
    const bool guessing = m_keyBeforePairing && !m_keyBeforePairing->key;
    return m_key.has_value() && !guessing;
}

void RobotClient::pair(const LinkKey &key)
{
    m_keyBeforePairing = KeysBeforePairing{m_explicitKey, m_key};
    m_explicitKey = key;
    if (m_ready && m_hello.signaturesRequired)
        m_key = key;
    checkPairing();
}

void RobotClient::checkPairing()
{
    Pending p;
    p.frame = encodeEmpty(MessageType::AuthCheck, 0);
    m_queue.push_back(std::move(p));
    pump();
}

} // namespace loco
