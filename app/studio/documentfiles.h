// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/studiodocument.h"

#include <QObject>
#include <QString>

class QWidget;

namespace loco {

class RecentFiles;
class RecoveryStore;

// The studio's file handling: opening robots, projects and gaits, saving a
// project or a .grid, New, the unsaved-changes question and the crash
// recovery copy. Dialogs are parented to the given window. Opening and New
// replace the document (StudioDocument::replace), and every dock resets
// itself on documentReplaced(); the window only follows the title.
class DocumentFiles final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(DocumentFiles)

public:
    DocumentFiles(StudioDocument *document, RecentFiles *recent, QWidget *window);

    // A .grid (invalid ones may open as a draft: the dialog asks), a
    // .locoproj or a gait .json (added to the project). Refusing keeps the
    // open work. Returns true when something was opened.
    bool open(const QString &path);
    bool openGait(const QString &path);
    void chooseAndOpen(const QString &robotsDirectory);

    // Save writes back where the work came from: the project (if it is
    // still there), or the .grid it was opened from; otherwise it asks like
    // Save As, proposing the project's own name.
    bool save();
    bool saveAs();
    bool saveProject(const QString &path);
    // Writes the robot (a draft too). The document only becomes clean when
    // it holds nothing a .grid cannot keep (gaits, runs).
    bool saveGrid(const QString &path);
    void newProject();
    // Asks about unsaved changes; false when the user cancels.
    bool maybeSave();

    QString projectPath() const { return m_projectPath; }
    QString currentFile() const;

    // This instance's own recovery copy (writeRecoveryCopy, discardRecoveryCopy).
    void setRecoveryPath(const QString &path) { m_recoveryPath = path; }
    QString recoveryPath() const { return m_recoveryPath; }
    // The copy comes from the store, and offerRecovery offers the copies
    // other instances left behind when they ended without saving.
    void setRecoveryStore(RecoveryStore *store);
    void writeRecoveryCopy();
    // Names each copy's robot and file in the question. A restored copy
    // keeps the file its work belongs to. Returns whether one was restored.
    bool offerRecovery();
    void discardRecoveryCopy();

Q_SIGNALS:
    void recentFilesChanged();
    void titleChanged();
    void statusMessage(const QString &message, int timeoutMs);

private:
    bool openRobot(const QString &path);
    void startOver(const GridCells &cells, const QString &name, const QString &description, const QString &fileName);
    void nameAfter(const QString &path);
    void remember(const QString &path);

    StudioDocument *m_document;
    RecentFiles *m_recent;
    QWidget *m_window;
    QString m_projectPath; // "" until saved as or opened from a project
    QString m_recoveryPath;
    RecoveryStore *m_recoveryStore = nullptr; // not owned
};

} // namespace loco
