// SPDX-License-Identifier: GPL-3.0-or-later
#include "plotexport.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QSvgGenerator>
#include "qcustomplotheader.h"

#include <cstdio>

namespace loco {

namespace {

bool writePng(QCustomPlot *plot, const QString &path, int width, int height)
{
    const QPixmap pixmap = plot->toPixmap(width, height);
    QSaveFile file(path);
    return !pixmap.isNull() && file.open(QIODevice::WriteOnly) && pixmap.save(&file, "PNG") && file.commit();
}

bool writeSvg(QCustomPlot *plot, const QString &path, int width, int height)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return false;
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setSize(QSize(width, height));
    generator.setViewBox(QRect(0, 0, width, height));
    generator.setResolution(plot->logicalDpiX()); // fonts keep their on-screen size relative to the plot
    generator.setTitle(QFileInfo(path).completeBaseName());
    generator.setDescription(QStringLiteral("LocoStudio plot"));
    QCPPainter painter;
    if (!painter.begin(&generator))
        return false;
    // Vector output: no pixmap caching, no pixel-grid tricks.
    painter.setMode(QCPPainter::pmVectorized);
    plot->toPainter(&painter, width, height);
    painter.end();
    return file.commit();
}

bool writePdf(QCustomPlot *plot, const QString &path, int width, int height)
{
    // savePdf writes in place; a temporary name plus rename(2) keeps the
    // old file whole if anything fails.
    const QString partial = path + QStringLiteral(".part");
    if (!plot->savePdf(partial, width, height) || QFileInfo(partial).size() == 0) {
        QFile::remove(partial);
        return false;
    }
    if (std::rename(QFile::encodeName(partial).constData(), QFile::encodeName(path).constData()) != 0) {
        QFile::remove(partial);
        return false;
    }
    return true;
}

} // namespace

bool exportPlot(QCustomPlot *plot, const QString &path, int width, int height)
{
    if (!plot)
        return false;
    if (width <= 0 || height <= 0) {
        const bool laidOut = plot->testAttribute(Qt::WA_Resized) || plot->isVisible();
        width = laidOut ? plot->width() : 800;
        height = laidOut ? plot->height() : 500;
    }
    if (width <= 0 || height <= 0)
        return false;
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("png"))
        return writePng(plot, path, width, height);
    if (suffix == QLatin1String("svg"))
        return writeSvg(plot, path, width, height);
    if (suffix == QLatin1String("pdf"))
        return writePdf(plot, path, width, height);
    return false;
}

} // namespace loco
