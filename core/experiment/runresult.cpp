// SPDX-License-Identifier: GPL-3.0-or-later
#include "runresult.h"

#include <QDataStream>
#include <QIODevice>

namespace loco {

namespace {
constexpr quint32 kMagic = 0x4C4F5252; // "LORR"
}

QByteArray RunResult::serialize() const
{
    QByteArray bytes;
    QDataStream out(&bytes, QIODevice::WriteOnly);
    out.setVersion(QDataStream::Qt_6_4);
    out << kMagic << quint64(index) << runJson << historyCsv << bestJson << failuresCsv;
    return bytes;
}

std::optional<RunResult> RunResult::deserialize(const QByteArray &bytes)
{
    QDataStream in(bytes);
    in.setVersion(QDataStream::Qt_6_4);
    quint32 magic = 0;
    quint64 index = 0;
    RunResult r;
    in >> magic >> index >> r.runJson >> r.historyCsv >> r.bestJson >> r.failuresCsv;
    if (in.status() != QDataStream::Ok || magic != kMagic)
        return std::nullopt;
    r.index = static_cast<std::size_t>(index);
    return r;
}

} // namespace loco
