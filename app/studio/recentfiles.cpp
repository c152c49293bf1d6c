// SPDX-License-Identifier: GPL-3.0-or-later
#include "recentfiles.h"

#include <QFileInfo>

namespace loco {

namespace {
const QString kKey = QStringLiteral("recentFiles");
}

QStringList RecentFiles::files() const
{
    return m_settings.value(kKey).toStringList();
}

void RecentFiles::add(const QString &path)
{
    // One entry per file, however it was reached (a symlink, "..").
    const QFileInfo info(path);
    const QString absolute = info.exists() ? info.canonicalFilePath() : info.absoluteFilePath();
    QStringList list = files();
    list.removeIf([&absolute](const QString &p) {
        const QFileInfo other(p);
        return (other.exists() ? other.canonicalFilePath() : other.absoluteFilePath()) == absolute;
    });
    list.prepend(absolute);
    while (list.size() > kMaxEntries)
        list.removeLast();
    store(list);
}

void RecentFiles::remove(const QString &path)
{
    QStringList list = files();
    list.removeAll(QFileInfo(path).absoluteFilePath());
    store(list);
}

void RecentFiles::clear()
{
    store({});
}

void RecentFiles::store(const QStringList &files)
{
    m_settings.setValue(kKey, files);
}

} // namespace loco
