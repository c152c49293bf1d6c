#include "documentexports.h"

#include "atomicfile.h"
#include "export/cfirmwarewriter.h"
#include "export/urdfwriter.h"
#include "gait/gait.h"
#include "studiodocument.h"

#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QWidget>

namespace loco {

namespace {

QString writeText(const QString &path, const std::string &text)
{
    if (const auto error = writeFileAtomically(path, QByteArray::fromStdString(text)))
        return QStringLiteral("%1: %2").arg(QDir::toNativeSeparators(path), QString::fromStdString(*error));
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
    const int index = m_document->currentGait();
    if (index < 0)
        return tr("Choose a gait in the Gaits dock first.");
    if (!m_document->gaitFits(index))
        return tr("The current gait was made for another robot.");
    return {};
}

QString DocumentExports::exportUrdf(const QString &path) const
{
    if (const QString why = whyNoUrdf(); !why.isEmpty())
        return why;
    return writeText(path, organismToUrdf(*m_document->organism()));
}

QString DocumentExports::exportFirmware(const QString &path) const
{
    if (const QString why = whyNoGait(); !why.isEmpty())
        return why;
    const NamedGait &named = m_document->gaits()[static_cast<std::size_t>(m_document->currentGait())];
    Error error;
    // The gait's name records where it came from, as the file name does for the CLI.
    const auto source = gaitToC(named.gait, named.name.toStdString(), error);
    if (!source)
        return QString::fromStdString(error.message);
    return writeText(path, *source);
}

QString DocumentExports::exportGait(const QString &path) const
{
    if (const QString why = whyNoGait(); !why.isEmpty())
        return why;
    const NamedGait &named = m_document->gaits()[static_cast<std::size_t>(m_document->currentGait())];
    if (const auto error = saveGaitFile(named.gait, path.toStdString()))
        return QString::fromStdString(error->toString());
    return {};
}

void DocumentExports::finish(const QString &error, const QString &path, const QString &title)
{
    if (!error.isEmpty())
        QMessageBox::warning(m_window, title, error);
    else
        Q_EMIT statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 6000);
}

void DocumentExports::chooseAndExportUrdf()
{
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Export robot as URDF"),
                                                      suggested(m_document->name(), QStringLiteral(".urdf")),
                                                      tr("URDF robots (*.urdf);;All files (*)"));
    if (!path.isEmpty())
        finish(exportUrdf(path), path, tr("Export robot as URDF"));
}

QString DocumentExports::currentGaitName() const
{
    const int index = m_document->currentGait();
    return index >= 0 && index < static_cast<int>(m_document->gaits().size())
               ? m_document->gaits()[static_cast<std::size_t>(index)].name
               : QString();
}

void DocumentExports::chooseAndExportFirmware()
{
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Export gait as firmware C"),
                                                      suggested(currentGaitName(), QStringLiteral(".c")),
                                                      tr("C sources (*.c);;All files (*)"));
    if (!path.isEmpty())
        finish(exportFirmware(path), path, tr("Export gait as firmware C"));
}

void DocumentExports::chooseAndExportGait()
{
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Export gait file"),
                                                      suggested(currentGaitName(), QStringLiteral(".json")),
                                                      tr("Gaits (*.json);;All files (*)"));
    if (!path.isEmpty())
        finish(exportGait(path), path, tr("Export gait file"));
}

} // namespace loco
