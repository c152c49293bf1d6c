// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>

class QWidget;

namespace loco {

class StudioDocument;

// File ▸ Export: the document's robot as URDF or MJCF, the gait that plays
// as C99 firmware or as a gait file, with the same code the command line
// uses (`loco export urdf`, `loco export c`, `loco optimize --out`). All of
// it follows the played scene (StudioDocument::playedScene): its gait, with
// its physics in the firmware's LOCO_GAIT_DT; the robot models take the
// project's physics.
class DocumentExports final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(DocumentExports)

public:
    DocumentExports(StudioDocument *document, QWidget *window);

    // Ask for a file name, write, and say what happened.
    void chooseAndExportUrdf();
    void chooseAndExportMjcf();
    void chooseAndExportFirmware();
    void chooseAndExportGait();

    // The writing itself: the message of what went wrong, or empty.
    QString exportUrdf(const QString &path) const;
    QString exportMjcf(const QString &path) const; // as `loco export mjcf`
    QString exportFirmware(const QString &path) const;
    QString exportGait(const QString &path) const;

    // Why an export cannot be made now (no valid robot, no fitting gait),
    // or empty; the menu's actions are enabled by these.
    QString whyNoUrdf() const;
    QString whyNoGait() const;

Q_SIGNALS:
    void statusMessage(const QString &message, int timeoutMs);

private:
    void chooseAndExport(const QString &title, const QString &name, const QString &suffix, const QString &filter,
                         QString (DocumentExports::*write)(const QString &) const);
    QString currentGaitName() const;

    StudioDocument *m_document;
    QWidget *m_window;
};

} // namespace loco
