// SPDX-License-Identifier: GPL-3.0-or-later
#include "uploadassembler.h"

#include <QCryptographicHash>

#include <algorithm>
#include <cstring>

namespace loco {

Sha256 sha256Of(std::span<const std::uint8_t> bytes)
{
    const QByteArray digest = QCryptographicHash::hash(
        QByteArrayView(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size())),
        QCryptographicHash::Sha256);
    Sha256 out{};
    std::memcpy(out.data(), digest.constData(), out.size());
    return out;
}

Result<void, NackReason> UploadAssembler::begin(std::uint32_t totalSize, const Sha256 &sha256)
{
    abort();
    if (totalSize == 0 || totalSize > protocol::kMaxGaitBytes)
        return NackReason::PayloadTooLarge;
    m_active = true;
    m_total = totalSize;
    m_sha = sha256;
    m_bytes.reserve(totalSize);
    return {};
}

Result<void, NackReason> UploadAssembler::chunk(std::uint32_t offset, std::span<const std::uint8_t> data)
{
    if (!m_active)
        return NackReason::NotUploading;
    const std::size_t have = m_bytes.size();
    const std::size_t end = std::size_t(offset) + data.size();
    if (end > m_total)
        return NackReason::BadOffset;
    if (offset == have) {
        m_bytes.insert(m_bytes.end(), data.begin(), data.end());
        return {};
    }
    if (end <= have && std::equal(data.begin(), data.end(), m_bytes.begin() + offset))
        return {}; // a retransmission of what we hold
    return NackReason::BadOffset;
}

Result<std::vector<std::uint8_t>, NackReason> UploadAssembler::commit(const Sha256 &sha256)
{
    if (!m_active)
        return NackReason::NotUploading;
    if (m_bytes.size() != m_total) {
        // Keep the upload: the missing chunks may still come.
        return NackReason::Incomplete;
    }
    const bool announced = sha256 == m_sha;
    const bool verified = announced && sha256Of(m_bytes) == m_sha;
    if (!verified) {
        abort();
        return NackReason::HashMismatch;
    }
    std::vector<std::uint8_t> bytes = std::move(m_bytes);
    abort();
    return bytes;
}

void UploadAssembler::abort()
{
    m_active = false;
    m_total = 0;
    m_bytes.clear();
}

} // namespace loco
