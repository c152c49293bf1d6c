// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCoreApplication>
#include <QString>
#include <QStringList>

namespace loco {

// The shipped robots' descriptions in the studio's language. A robot file's
// header says what the robot is in English; for the robots shipped in
// robots/ the studio keeps a table of those sentences, keyed by file name,
// whose translations live in the studio's catalogue like any other text.
// Only a shipped file whose description is still the table's sentence is
// translated: a user's own robot, or a shipped one whose description was
// edited, shows its own words.
class RobotDescriptions final
{
    Q_DECLARE_TR_FUNCTIONS(RobotDescriptions)

public:
    // `description` as read from `fileName` (a path or a bare name), in the current language.
    static QString translated(const QString &fileName, const QString &description);
    // The shipped robots' file names ("cross.grid", ...), in the table's order.
    static QStringList shippedFiles();
    // The English sentence the table holds for a shipped file; empty for any other.
    static QString english(const QString &fileName);
};

} // namespace loco
