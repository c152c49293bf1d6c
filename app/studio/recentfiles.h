// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSettings>
#include <QStringList>

namespace loco {

// The most-recently-opened robot files, newest first, kept in settings.
class RecentFiles final
{
public:
    static constexpr int kMaxEntries = 8;

    explicit RecentFiles(QSettings &settings) : m_settings(settings) {}

    QStringList files() const;
    void add(const QString &path);
    void remove(const QString &path);
    void clear();

private:
    void store(const QStringList &files);
    QSettings &m_settings;
};

} // namespace loco
