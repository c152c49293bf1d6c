// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDateTime>
#include <QLockFile>
#include <QString>

#include <memory>
#include <vector>

namespace loco {

// Crash-recovery copies, one per running studio: each instance writes its
// own `instance-<pid>-<n>.locoproj` in one folder and holds a lock file of
// the same name while it runs. A copy is offered for recovery only when its
// owner is gone (the lock's process no longer exists), so a second studio
// never offers, overwrites or deletes the copy of one still running.
class RecoveryStore final
{
public:
    struct Orphan
    {
        QString path;             // the copy
        QDateTime modified;
        std::shared_ptr<QLockFile> lock; // held, so no other instance takes it meanwhile
    };

    explicit RecoveryStore(QString folder);
    ~RecoveryStore();
    RecoveryStore(const RecoveryStore &) = delete;
    RecoveryStore &operator=(const RecoveryStore &) = delete;

    // Takes this instance's lock and names its copy; false if the folder
    // cannot be written (then there is no copy).
    bool claim();
    QString ownCopyPath() const { return m_ownCopy; }
    QString folder() const { return m_folder; }

    // Copies whose owner is gone, newest first.
    std::vector<Orphan> orphans() const;
    // Deletes an orphan's copy and its lock.
    static void discard(const Orphan &orphan);

private:
    QString m_folder;
    QString m_ownCopy;
    std::unique_ptr<QLockFile> m_ownLock;
};

} // namespace loco
