// SPDX-License-Identifier: GPL-3.0-or-later
#include "reportfigure.h"

#include "plot/plotexport.h"
#include "plot/qcustomplotheader.h"

#include <QDir>
#include <QFile>

#include <array>
#include <memory>

namespace loco {

QColor reportColor(int index)
{
    // Okabe–Ito: distinguishable with the common colour-vision deficiencies.
    static const std::array<QColor, 7> palette{QColor(0, 114, 178),  QColor(213, 94, 0),   QColor(0, 158, 115),
                                               QColor(204, 121, 167), QColor(230, 159, 0), QColor(86, 180, 233),
                                               QColor(0, 0, 0)};
    return palette[static_cast<std::size_t>(index) % palette.size()];
}

void placeLegendRight(QCustomPlot *plot)
{
    plot->legend->setVisible(true);
    plot->legend->setFont(plot->font());
    plot->legend->setBrush(Qt::white);
    plot->axisRect()->insetLayout()->take(plot->legend);
    // A side column: the legend at its top, an empty element taking the rest.
    auto *side = new QCPLayoutGrid;
    plot->plotLayout()->addElement(0, 1, side);
    side->addElement(0, 0, plot->legend);
    side->addElement(1, 0, new QCPLayoutElement(plot));
    side->setRowStretchFactor(0, 0.001);
    side->setMargins(QMargins(0, 0, 4, 0)); // room for the legend's right border inside the image
    plot->plotLayout()->setColumnStretchFactor(1, 0.001);
}

void addReportTitle(QCustomPlot *plot, const QString &title)
{
    plot->plotLayout()->insertRow(0);
    QFont font = plot->font();
    font.setBold(true);
    font.setPointSizeF(font.pointSizeF() * 1.1);
    plot->plotLayout()->addElement(0, 0, new QCPTextElement(plot, title, font));
}

bool renderReportFigure(const QString &dir, ReportFigure &figure, const std::function<void(QCustomPlot *)> &draw,
                        QString *error, int width, int height)
{
    const QString folder = QDir(dir).filePath(QStringLiteral("figures"));
    if (!QDir().mkpath(folder)) {
        if (error)
            *error = folder + QStringLiteral(": cannot create the folder");
        return false;
    }
    const auto plot = std::make_unique<QCustomPlot>();
    plot->resize(width, height);
    plot->setBackground(Qt::white);
    draw(plot.get());
    plot->replot();
    const QString base = QDir(folder).filePath(figure.name);
    for (const QString &suffix : {QStringLiteral(".png"), QStringLiteral(".svg")}) {
        if (!exportPlot(plot.get(), base + suffix, width, height)) {
            if (error)
                *error = base + suffix + QStringLiteral(": cannot write the figure");
            return false;
        }
    }
    QFile png(base + QStringLiteral(".png"));
    if (!png.open(QIODevice::ReadOnly)) {
        if (error)
            *error = base + QStringLiteral(".png: cannot read back: ") + png.errorString();
        return false;
    }
    figure.png = png.readAll();
    return true;
}

} // namespace loco
