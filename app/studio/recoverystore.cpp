// SPDX-License-Identifier: GPL-3.0-or-later
#include "recoverystore.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace loco {

namespace {

QString lockPathOf(const QString &copyPath)
{
    return copyPath.left(copyPath.size() - QStringLiteral(".locoproj").size()) + QStringLiteral(".lock");
}

} // namespace

RecoveryStore::RecoveryStore(QString folder) : m_folder(std::move(folder)) {}

RecoveryStore::~RecoveryStore()
{
    // A clean exit leaves nothing to recover (the copy is discarded by
    // whoever saved or closed); the lock goes with this object.
    m_ownLock.reset();
}

bool RecoveryStore::claim()
{
    if (!QDir().mkpath(m_folder))
        return false;
    const QString base = QStringLiteral("%1/instance-%2-").arg(m_folder).arg(QCoreApplication::applicationPid());
    for (int n = 0; n < 1000; ++n) {
        const QString copy = base + QString::number(n) + QStringLiteral(".locoproj");
        auto lock = std::make_unique<QLockFile>(lockPathOf(copy));
        lock->setStaleLockTime(0); // stale only when its process is gone, never by age
        if (lock->tryLock(0)) {
            m_ownLock = std::move(lock);
            m_ownCopy = copy;
            return true;
        }
    }
    return false;
}

std::vector<RecoveryStore::Orphan> RecoveryStore::orphans() const
{
    std::vector<Orphan> found;
    const QFileInfoList copies =
        QDir(m_folder).entryInfoList({QStringLiteral("*.locoproj")}, QDir::Files, QDir::Time);
    for (const QFileInfo &info : copies) {
        const QString path = info.absoluteFilePath();
        if (path == QFileInfo(m_ownCopy).absoluteFilePath())
            continue;
        auto lock = std::make_shared<QLockFile>(lockPathOf(path));
        lock->setStaleLockTime(0);
        // tryLock removes a lock whose process is gone and takes it; it
        // fails while the owner runs, and that copy is not ours to offer.
        if (!lock->tryLock(0))
            continue;
        found.push_back({path, info.lastModified(), std::move(lock)});
    }
    std::sort(found.begin(), found.end(), [](const Orphan &a, const Orphan &b) { return a.modified > b.modified; });
    return found;
}

void RecoveryStore::discard(const Orphan &orphan)
{
    QFile::remove(orphan.path);
    if (orphan.lock)
        orphan.lock->unlock(); // removes the lock file
}

} // namespace loco
