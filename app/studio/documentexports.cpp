// SPDX-License-Identifier: GPL-3.0-or-later
#include "documentexports.h"

#include "atomicfile.h"
#include "export/cfirmwarewriter.h"
#include "export/mjcfwriter.h"
#include "export/urdfwriter.h"
#include "gait/gait.h"
#include "document/studiodocument.h"

#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QWidget>

namespace loco {

namespace {

QString writeText(const QString &path, const std::string &text)
{
    if (const auto written = writeFileAtomically(path, QByteArray::fromStdString(text)); !written)
        return QStringLiteral("%1: %2").arg(QDir::toNativeSeparators(path), QString::fromStdString(written.error().message));
    return {};
}

// A file name from the robot's or gait's name, safe on every file system.
QString suggested(const QString &name, const QString &suffix)
{
    QString base = name.isEmpty() ? QStringLiteral("untitled") : name;
    for (QChar &c : base)
        if (!c.isLetterOrNumber() && c != QLatin1Char('-') && c != QLatin1Char('_'))
            c = QLatin1Char('_');
    return base + suffix;
}

} // namespace

DocumentExports::DocumentExports(StudioDocument *document, QWidget *window)
    : QObject(window), m_document(document), m_window(window)
{
}

QString DocumentExports::whyNoUrdf() const
{
    return m_document->organism() ? QString() : tr("The robot is not valid yet.");
}

QString DocumentExports::whyNoGait() const
{
    // No gait chosen: the built-in travelling wave, as the view plays it.
    const auto scene = m_document->playedScene();
    if (!scene)
        return tr("The robot is not valid yet.");
    if (scene->refused)
        return tr("The current gait was made for another robot.");
    return {};
}

// The robot models take the project's physics (masses, limits, gains,
// friction: the Optimizer dock's), whatever gait plays: they describe the
// robot, not a run. With no gait chosen that is the played scene's too.
QString DocumentExports::exportUrdf(const QString &path) const
{
    if (const QString why = whyNoUrdf(); !why.isEmpty())
        return why;
    return writeText(path, organismToUrdf(*m_document->organism(), m_document->physics()));
}

QString DocumentExports::exportMjcf(const QString &path) const
{
    if (const QString why = whyNoUrdf(); !why.isEmpty())
        return why;
    return writeText(path, organismToMjcf(*m_document->organism(), m_document->physics()));
}

QString DocumentExports::exportFirmware(const QString &path) const
{
    if (const QString why = whyNoGait(); !why.isEmpty())
        return why;
    const NamedGait named = m_document->playedScene()->gait;
    // The gait's name records where it came from, as the file name does for
    // the CLI; its config (LOCO_GAIT_DT) is the played scene's physics.
    const auto source = gaitToC(named.gait, named.name.toStdString());
    if (!source)
        return QString::fromStdString(source.error().message);
    return writeText(path, *source);
}

QString DocumentExports::exportGait(const QString &path) const
{
    if (const QString why = whyNoGait(); !why.isEmpty())
        return why;
    const NamedGait named = m_document->playedScene()->gait;
    if (const auto saved = saveGaitFile(named.gait, path.toStdString()); !saved)
        return QString::fromStdString(saved.error().toString());
    return {};
}

// Asks for a file (named after `name`), writes it with `write`, and says
// what happened: every export of the menu goes this way.
void DocumentExports::chooseAndExport(const QString &title, const QString &name, const QString &suffix,
                                      const QString &filter, QString (DocumentExports::*write)(const QString &) const)
{
    const QString path = QFileDialog::getSaveFileName(m_window, title, suggested(name, suffix), filter);
    if (path.isEmpty())
        return;
    if (const QString error = (this->*write)(path); !error.isEmpty())
        QMessageBox::warning(m_window, title, error);
    else
        Q_EMIT statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 6000);
}

QString DocumentExports::currentGaitName() const
{
    const auto scene = m_document->playedScene();
    return scene ? scene->chosen().name : QString();
}

void DocumentExports::chooseAndExportUrdf()
{
    chooseAndExport(tr("Export robot as URDF"), m_document->name(), QStringLiteral(".urdf"),
                    tr("URDF robots (*.urdf);;All files (*)"), &DocumentExports::exportUrdf);
}

void DocumentExports::chooseAndExportMjcf()
{
    chooseAndExport(tr("Export robot as MJCF"), m_document->name(), QStringLiteral(".xml"),
                    tr("MuJoCo models (*.xml);;All files (*)"), &DocumentExports::exportMjcf);
}

void DocumentExports::chooseAndExportFirmware()
{
    chooseAndExport(tr("Export gait as firmware C"), currentGaitName(), QStringLiteral(".c"),
                    tr("C sources (*.c);;All files (*)"), &DocumentExports::exportFirmware);
}

void DocumentExports::chooseAndExportGait()
{
    chooseAndExport(tr("Export gait file"), currentGaitName(), QStringLiteral(".json"),
                    tr("Gaits (*.json);;All files (*)"), &DocumentExports::exportGait);
}

} // namespace loco
