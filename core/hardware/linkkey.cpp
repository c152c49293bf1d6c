// SPDX-License-Identifier: GPL-3.0-or-later
#include "linkkey.h"

#include "boundedfile.h"

#include <QFile>
#include <QMessageAuthenticationCode>
#include <QRandomGenerator>
#include <QSaveFile>
#include <QStringList>

#include <cstring>

namespace loco {

LinkKey LinkKey::generate()
{
    std::array<quint32, kSize / 4> words{};
    QRandomGenerator::system()->generate(words.begin(), words.end());
    LinkKey key;
    std::memcpy(key.m_bytes.data(), words.data(), kSize); // bytes have no alignment to fill them as words
    return key;
}

std::uint64_t randomSessionNonce()
{
    return QRandomGenerator::system()->generate64();
}

std::optional<LinkKey> LinkKey::fromText(const QString &text)
{
    QString hex;
    for (const QChar c : text)
        if (c != QLatin1Char('-') && !c.isSpace())
            hex += c;
    if (hex.size() != 2 * qsizetype(kSize))
        return std::nullopt;
    const QByteArray bytes = QByteArray::fromHex(hex.toLatin1());
    if (bytes.size() != qsizetype(kSize) || bytes.toHex() != hex.toLower().toLatin1())
        return std::nullopt; // a non-hex digit
    LinkKey key;
    std::copy(bytes.begin(), bytes.end(), key.m_bytes.begin());
    return key;
}

QString LinkKey::toHex() const
{
    return QString::fromLatin1(
        QByteArray(reinterpret_cast<const char *>(m_bytes.data()), qsizetype(kSize)).toHex());
}

QString LinkKey::pairingCode() const
{
    const QString hex = toHex();
    QStringList groups;
    for (qsizetype i = 0; i < hex.size(); i += 4)
        groups << hex.mid(i, 4);
    return groups.join(QLatin1Char('-'));
}

Result<LinkKey> LinkKey::load(const QString &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kLinkKey);
    if (!bytes)
        return bytes.error();
    const QByteArray firstLine = bytes->left(bytes->indexOf('\n'));
    auto key = fromText(QString::fromLatin1(firstLine).trimmed());
    if (!key)
        return Error{path.toStdString(), 1, 1, "expected a key of 64 hex digits"};
    return *key;
}

Result<void> LinkKey::save(const QString &path) const
{
    const auto failure = [&](const QString &why) { return Error{path.toStdString(), 0, 0, why.toStdString()}; };
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return failure(file.errorString());
    // Owner-only before the secret is written.
    file.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    file.write(toHex().toLatin1() + '\n');
    if (!file.commit())
        return failure(file.errorString());
    if (!QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner))
        return failure(QStringLiteral("cannot make it readable by its owner only"));
    return success();
}

std::array<std::uint8_t, protocol::kMacSize> LinkKey::mac(const Frame &frame, std::uint64_t sessionNonce) const
{
    Frame header = frame;
    header.isSigned = true; // the flag a signed frame carries is part of what is signed
    QMessageAuthenticationCode hmac(QCryptographicHash::Sha256,
                                    QByteArray(reinterpret_cast<const char *>(m_bytes.data()), qsizetype(kSize)));
    const auto head = frameHeaderBytes(header);
    hmac.addData(reinterpret_cast<const char *>(head.data()), qsizetype(head.size()));
    hmac.addData(reinterpret_cast<const char *>(frame.payload.data()), qsizetype(frame.payload.size()));
    std::array<char, 16> tail{};
    for (int i = 0; i < 8; ++i) {
        tail[std::size_t(i)] = char(sessionNonce >> (8 * i));
        tail[std::size_t(8 + i)] = char(frame.counter >> (8 * i));
    }
    hmac.addData(tail.data(), qsizetype(tail.size()));
    const QByteArray digest = hmac.result();
    std::array<std::uint8_t, protocol::kMacSize> out{};
    std::copy(digest.begin(), digest.begin() + qsizetype(out.size()), out.begin());
    return out;
}

void LinkKey::sign(Frame &frame, std::uint64_t sessionNonce, std::uint64_t counter) const
{
    frame.version = protocol::kVersion;
    frame.isSigned = true;
    frame.counter = counter;
    frame.mac = mac(frame, sessionNonce);
}

bool LinkKey::verify(const Frame &frame, std::uint64_t sessionNonce) const
{
    if (!frame.isSigned)
        return false;
    const auto expected = mac(frame, sessionNonce);
    std::uint8_t difference = 0;
    for (std::size_t i = 0; i < expected.size(); ++i)
        difference |= std::uint8_t(expected[i] ^ frame.mac[i]);
    return difference == 0;
}

std::array<std::uint8_t, 32> LinkKey::hmacSha256(std::span<const std::uint8_t> bytes) const
{
    QMessageAuthenticationCode hmac(QCryptographicHash::Sha256,
                                    QByteArray(reinterpret_cast<const char *>(m_bytes.data()), qsizetype(kSize)));
    hmac.addData(reinterpret_cast<const char *>(bytes.data()), qsizetype(bytes.size()));
    const QByteArray digest = hmac.result();
    std::array<std::uint8_t, 32> out{};
    std::copy(digest.begin(), digest.begin() + qsizetype(out.size()), out.begin());
    return out;
}

} // namespace loco
