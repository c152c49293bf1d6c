// SPDX-License-Identifier: GPL-3.0-or-later
#include "documentfiles.h"

#include "document/griddraft.h"
#include "document/gaitcommands.h"
#include "gait/gait.h"
#include "organism/gridfile.h"
#include "document/projectfile.h"
#include "recentfiles.h"
#include "recoverystore.h"
#include "document/studiodocument.h"
#include "atomicfile.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QUndoStack>
#include <QWidget>

namespace loco {

namespace {

bool isProjectFile(const QString &path)
{
    return path.endsWith(QLatin1String(".locoproj"), Qt::CaseInsensitive);
}

bool isGridFile(const QString &path)
{
    return path.endsWith(QLatin1String(".grid"), Qt::CaseInsensitive);
}

} // namespace

DocumentFiles::DocumentFiles(StudioDocument *document, RecentFiles *recent, QWidget *window)
    : QObject(window), m_document(document), m_recent(recent), m_window(window)
{
}

QString DocumentFiles::currentFile() const
{
    return m_projectPath.isEmpty() ? m_document->fileName() : m_projectPath;
}

void DocumentFiles::remember(const QString &path)
{
    m_recent->add(path);
    Q_EMIT recentFilesChanged();
}

bool DocumentFiles::open(const QString &path)
{
    if (path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive))
        return openGait(path); // adds to the project; nothing to save first
    if (!maybeSave())
        return false;
    if (isProjectFile(path)) {
        if (auto error = ProjectFile::load(path, *m_document)) {
            QMessageBox::warning(m_window, tr("Cannot open project"),
                                 tr("%1 cannot be opened. The open project is unchanged.").arg(QFileInfo(path).fileName())
                                     + QStringLiteral("\n\n") + QString::fromStdString(error->toString()));
            return false;
        }
        m_projectPath = QFileInfo(path).absoluteFilePath();
    } else if (!openRobot(path)) {
        return false;
    }
    remember(path);
    Q_EMIT titleChanged();
    return true;
}

bool DocumentFiles::openRobot(const QString &path)
{
    const GridParseResult strict = loadGridFile(path.toStdString());
    if (!strict.ok()) {
        QStringList lines;
        for (const Error &e : strict.errors)
            lines << QString::fromStdString(e.toString());
        const GridDraft draft = readGridDraft(path);
        QMessageBox box(QMessageBox::Warning, tr("Cannot open robot"),
                        tr("%1 is not a valid robot file. The current robot is unchanged.").arg(QFileInfo(path).fileName()),
                        QMessageBox::Cancel, m_window);
        box.setObjectName(QStringLiteral("openErrorBox"));
        box.setInformativeText(lines.join(QLatin1Char('\n')));
        QPushButton *asDraft = draft.readable ? box.addButton(tr("Open as Draft"), QMessageBox::AcceptRole) : nullptr;
        box.setDefaultButton(QMessageBox::Cancel);
        box.exec();
        if (!asDraft || box.clickedButton() != static_cast<QAbstractButton *>(asDraft))
            return false;
        startOver(draft.cells, draft.name, draft.description, path);
    } else {
        startOver(StudioDocument::cellsOf(strict.organism), QString::fromStdString(strict.organism.name()),
                  QString::fromStdString(strict.organism.description()), QFileInfo(path).absoluteFilePath());
    }
    return true;
}

// A new robot (or none, for New) starts without the old one's gaits, runs,
// failures and history; the optimizer settings carry over, but for the
// training scenarios, which name the old robot's modules.
void DocumentFiles::startOver(const GridCells &cells, const QString &name, const QString &description,
                              const QString &fileName)
{
    StudioDocument::Content content;
    content.cells = cells;
    content.name = name;
    content.description = description;
    content.fileName = fileName;
    content.settings = m_document->settings().forAnotherRobot();
    m_projectPath.clear();
    m_document->replace(std::move(content));
}

bool DocumentFiles::openGait(const QString &path)
{
    auto gait = loadGaitFile(path.toStdString());
    if (!gait) {
        QMessageBox::warning(m_window, tr("Cannot open gait"), QString::fromStdString(gait.error().toString()));
        return false;
    }
    const QString name = QFileInfo(path).completeBaseName();
    const QString file = QFileInfo(path).fileName();
    auto *command = new AddGaitCommand(m_document, {name, std::move(*gait)}, [file] { return tr("Open gait %1").arg(file); });
    const int index = command->index();
    m_document->undoStack()->push(command); // adds it and makes it current
    if (!m_document->gaitFits(index))
        Q_EMIT statusMessage(tr("%1 was made for another robot; it is kept but cannot play.").arg(QFileInfo(path).fileName()),
                             6000);
    else if (m_document->gaits()[static_cast<std::size_t>(index)].gait.fitnessUnit == FitnessUnit::Metres)
        Q_EMIT statusMessage(tr("%1 is an older gait: its recorded fitness counts metres, not module lengths.")
                                 .arg(QFileInfo(path).fileName()),
                             8000);
    remember(path);
    return true;
}

void DocumentFiles::chooseAndOpen(const QString &robotsDirectory)
{
    const QString dir = currentFile().isEmpty() ? robotsDirectory : QFileInfo(currentFile()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Open"), dir,
        tr("Robots, projects and gaits (*.grid *.locoproj *.json);;Robot files (*.grid);;Projects (*.locoproj);;Gaits (*.json);;All files (*)"));
    if (!path.isEmpty())
        open(path);
}

// An unnamed robot takes the name of the file it is first saved as, so the
// title, the file and the robot link all call it the same.
void DocumentFiles::nameAfter(const QString &path)
{
    if (m_document->name().isEmpty())
        m_document->setGrid(m_document->cells(), QFileInfo(path).completeBaseName(), m_document->description());
}

bool DocumentFiles::saveProject(const QString &path)
{
    nameAfter(path);
    if (auto error = ProjectFile::save(*m_document, path)) {
        QMessageBox::warning(m_window, tr("Cannot save"), QString::fromStdString(error->toString()));
        return false;
    }
    m_projectPath = QFileInfo(path).absoluteFilePath();
    m_document->undoStack()->setClean();
    remember(path);
    Q_EMIT titleChanged();
    discardRecoveryCopy(); // saved: nothing left to recover
    Q_EMIT statusMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

bool DocumentFiles::saveGrid(const QString &path)
{
    nameAfter(path);
    if (auto written = writeFileAtomically(path, gridTextOf(*m_document).toUtf8()); !written) {
        QMessageBox::warning(m_window, tr("Cannot save"), tr("%1: %2").arg(path, QString::fromStdString(written.error().message)));
        return false;
    }
    const QString absolute = QFileInfo(path).absoluteFilePath();
    m_document->setFileName(absolute);
    remember(absolute);
    if (m_document->gaits().empty() && m_document->runs().empty() && m_projectPath.isEmpty()) {
        m_document->undoStack()->setClean();
        discardRecoveryCopy();
        Q_EMIT statusMessage(m_document->organism() ? tr("Saved %1").arg(QFileInfo(path).fileName())
                                                    : tr("Saved %1 as a draft: it is not a valid robot yet")
                                                          .arg(QFileInfo(path).fileName()),
                             5000);
    } else {
        // A .grid holds the shape only: the gaits and runs still need a project.
        Q_EMIT statusMessage(tr("Saved the robot to %1. Gaits and runs are kept only in a project: save the project too.")
                                 .arg(QFileInfo(path).fileName()),
                             8000);
    }
    Q_EMIT titleChanged();
    return true;
}

bool DocumentFiles::save()
{
    // A project file that is gone (moved, deleted, or never written for a
    // recovered copy) is not silently made again: Save As proposes it.
    if (!m_projectPath.isEmpty())
        return QFileInfo::exists(m_projectPath) ? saveProject(m_projectPath) : saveAs();
    if (isGridFile(m_document->fileName()) && m_document->gaits().empty() && m_document->runs().empty())
        return saveGrid(m_document->fileName());
    return saveAs();
}

bool DocumentFiles::saveAs()
{
    const QString name = m_document->name().isEmpty() ? tr("untitled") : m_document->name();
    const bool asGrid = m_projectPath.isEmpty() && isGridFile(m_document->fileName()) && m_document->gaits().empty()
                        && m_document->runs().empty();
    const QString projectFilter = tr("Projects (*.locoproj)");
    const QString gridFilter = tr("Robot files (*.grid)");
    QString filter = asGrid ? gridFilter : projectFilter;
    const QString start = !m_projectPath.isEmpty() ? m_projectPath
                          : asGrid                 ? m_document->fileName()
                                                   : name + QStringLiteral(".locoproj");
    QString path = QFileDialog::getSaveFileName(m_window, tr("Save As"), start, projectFilter + QStringLiteral(";;") + gridFilter,
                                                &filter);
    if (path.isEmpty())
        return false;
    const bool grid = isGridFile(path) || (!isProjectFile(path) && filter == gridFilter);
    if (grid && !isGridFile(path))
        path += QStringLiteral(".grid");
    else if (!grid && !isProjectFile(path))
        path += QStringLiteral(".locoproj");
    return grid ? saveGrid(path) : saveProject(path);
}

void DocumentFiles::newProject()
{
    if (!maybeSave())
        return;
    startOver({}, QString(), QString(), QString());
    Q_EMIT titleChanged();
}

bool DocumentFiles::maybeSave()
{
    if (m_document->undoStack()->isClean())
        return true;
    const auto answer = QMessageBox::question(m_window, tr("Unsaved changes"),
                                              tr("The project has unsaved changes. Save them first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                              QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    return answer == QMessageBox::Discard || (save() && m_document->undoStack()->isClean());
}

void DocumentFiles::writeRecoveryCopy()
{
    if (m_document->undoStack()->isClean() || m_recoveryPath.isEmpty())
        return;
    QDir().mkpath(QFileInfo(m_recoveryPath).absolutePath());
    ProjectFile::saveRecoveryCopy(*m_document, m_recoveryPath, currentFile());
}

void DocumentFiles::discardRecoveryCopy()
{
    if (!m_recoveryPath.isEmpty())
        QFile::remove(m_recoveryPath);
}

void DocumentFiles::setRecoveryStore(RecoveryStore *store)
{
    m_recoveryStore = store;
    m_recoveryPath = store ? store->ownCopyPath() : QString();
}

bool DocumentFiles::offerRecovery()
{
    if (!m_recoveryStore)
        return false;
    // Newest first; each copy is offered once: No discards it.
    for (const RecoveryStore::Orphan &orphan : m_recoveryStore->orphans()) {
        const auto copy = ProjectFile::readRecoveryCopy(orphan.path);
        const QString robot = copy && !copy->robotName.isEmpty() ? copy->robotName : tr("Untitled");
        const QString file = copy && !copy->workFile.isEmpty()
                                 ? QDir::toNativeSeparators(copy->workFile)
                                 : tr("never saved");
        const auto answer = QMessageBox::question(
            m_window, tr("Recover unsaved work"),
            tr("A LocoStudio window did not close normally. Restore its unsaved work on “%1” (%2), last written %3?")
                .arg(robot, file, QLocale().toString(orphan.modified, QLocale::LongFormat)),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        if (answer != QMessageBox::Yes) {
            RecoveryStore::discard(orphan);
            continue;
        }
        if (!maybeSave())
            return false; // kept for the next start
        Error error;
        const auto restored = ProjectFile::readRecoveryCopy(orphan.path, m_document, &error);
        if (!restored) {
            QMessageBox::warning(m_window, tr("Recover unsaved work"), QString::fromStdString(error.toString()));
            return false;
        }
        RecoveryStore::discard(orphan);
        // The work is saved where it belongs: its project (Save proposes it
        // again if it is gone), or the robot file it was opened from.
        const QString workFile = restored->workFile;
        m_projectPath = isProjectFile(workFile) ? QFileInfo(workFile).absoluteFilePath() : QString();
        m_document->setFileName(workFile);
        m_document->markModified(); // it is unsaved work
        Q_EMIT titleChanged();
        writeRecoveryCopy();        // now it is this instance's to keep
        return true;
    }
    return false;
}

} // namespace loco
