// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotdescriptions.h"

#include <QFileInfo>

#include <array>

namespace loco {

namespace {

struct Shipped
{
    const char *file;
    const char *description; // exactly as the file's `description:` says it
};

// One row per file in robots/; a test checks each against the file.
constexpr std::array kShipped = {
    Shipped{"cross.grid",
            QT_TRANSLATE_NOOP("RobotDescriptions", "Five modules in a plus sign: a pitching row of three along x with one "
                                                   "pitching arm on each side (thesis 4.2.6).")},
    Shipped{"lizard.grid",
            QT_TRANSLATE_NOOP("RobotDescriptions", "A six-module yawing spine along x with four short pitching legs.")},
    Shipped{"quadruped.grid",
            QT_TRANSLATE_NOOP("RobotDescriptions", "Sixteen modules: a four-module spine along x with four three-module "
                                                   "legs (thesis Fig. 2.1).")},
    Shipped{"s-shape.grid",
            QT_TRANSLATE_NOOP("RobotDescriptions", "Five modules in an S: two rows of two along x joined by one "
                                                   "cross-pitching module (thesis 4.2.6).")},
    Shipped{"snake3.grid",
            QT_TRANSLATE_NOOP("RobotDescriptions", "Three modules in a row, every hinge pitching in the x-z plane "
                                                   "(thesis 4.2.6).")},
    Shipped{"snake4.grid",
            QT_TRANSLATE_NOOP("RobotDescriptions", "Four modules in a row, every hinge pitching in the x-z plane "
                                                   "(thesis 4.2.6).")},
    Shipped{"snake5.grid",
            QT_TRANSLATE_NOOP("RobotDescriptions", "Five modules in a row, every hinge pitching in the x-z plane "
                                                   "(thesis 4.2.6).")},
};

const Shipped *find(const QString &fileName)
{
    const QString name = QFileInfo(fileName).fileName();
    for (const Shipped &s : kShipped)
        if (name == QLatin1String(s.file))
            return &s;
    return nullptr;
}

} // namespace

QString RobotDescriptions::translated(const QString &fileName, const QString &description)
{
    const Shipped *shipped = find(fileName);
    if (!shipped || description != QLatin1String(shipped->description))
        return description;
    return tr(shipped->description);
}

QStringList RobotDescriptions::shippedFiles()
{
    QStringList files;
    for (const Shipped &s : kShipped)
        files << QLatin1String(s.file);
    return files;
}

QString RobotDescriptions::english(const QString &fileName)
{
    const Shipped *shipped = find(fileName);
    return shipped ? QString::fromLatin1(shipped->description) : QString();
}

} // namespace loco
