// SPDX-License-Identifier: GPL-3.0-or-later
#include "editorpainter.h"

#include "modulepainter.h"
#include "modulepalette.h"

#include "organism/gridlimits.h"

#include <QPainter>
#include <QPalette>

#include <algorithm>

namespace loco {

namespace {

const QColor kProblemRed(210, 20, 20);
const QColor kFileProblemOrange(230, 120, 0);
const QColor kFailedGrey(150, 150, 155, 220);

double insetOf(const GridLayout &layout)
{
    return std::max(1.0, layout.cell() * 0.05);
}

void paintCells(QPainter &painter, const GridLayout &layout, const EditorScene &scene, const QPalette &palette)
{
    const GridFrame &f = layout.frame();
    // Cells where a module would break the 32x32 limit are greyed out.
    const GridFrame bounds = boundsOf(*scene.cells);
    if (!bounds.isEmpty()) {
        const QBrush hatch(palette.color(QPalette::Mid), Qt::Dense6Pattern);
        for (int r = f.top; r < f.top + f.rows; ++r) {
            for (int c = f.left; c < f.left + f.cols; ++c) {
                const GridFrame with = bounds.united({r, c, 1, 1});
                if (with.rows > grid::kMaxRows || with.cols > grid::kMaxColumns)
                    painter.fillRect(layout.cellRect({r, c}), hatch);
            }
        }
    }
    const QRectF all = layout.frameRect();
    painter.setPen(QPen(palette.color(QPalette::Mid), 1, Qt::DotLine));
    for (int r = 0; r <= f.rows; ++r) {
        const double y = all.top() + r * layout.cell();
        painter.drawLine(QPointF(all.left(), y), QPointF(all.right(), y));
    }
    for (int c = 0; c <= f.cols; ++c) {
        const double x = all.left() + c * layout.cell();
        painter.drawLine(QPointF(x, all.top()), QPointF(x, all.bottom()));
    }
}

void paintModules(QPainter &painter, const GridLayout &layout, const EditorScene &scene)
{
    const double inset = insetOf(layout);
    int id = 0;
    for (const auto &[cell, orientation] : *scene.cells) { // reading order: GridCell sorts by row, then column
        ++id;
        const QRectF rect = layout.cellRect(cell).adjusted(inset, inset, -inset, -inset);
        paintModule(painter, rect, orientation, id, false);
        const bool failed = scene.failures && scene.failures->failures().count(id);
        if (scene.stray && scene.stray->count(cell)) {
            // Not part of the largest piece: red outline and hatch.
            painter.setPen(QPen(kProblemRed, std::max(2.0, layout.cell() * 0.06)));
            painter.setBrush(QBrush(QColor(210, 20, 20, 170), Qt::BDiagPattern));
            painter.drawRoundedRect(rect.adjusted(-inset / 2, -inset / 2, inset / 2, inset / 2), 4, 4);
        }
        if (failed) {
            // As in the 3D view: the colour goes grey and the module is
            // crossed out, so no failed module passes for a healthy red one.
            painter.setPen(Qt::NoPen);
            painter.setBrush(kFailedGrey);
            painter.drawRoundedRect(rect, 4, 4);
            painter.setBrush(QBrush(QColor(60, 60, 60, 140), Qt::BDiagPattern));
            painter.drawRoundedRect(rect, 4, 4);
            const QRectF cross = rect.adjusted(rect.width() * 0.18, rect.height() * 0.18, -rect.width() * 0.18,
                                               -rect.height() * 0.18);
            painter.setPen(QPen(QColor(35, 35, 35), std::max(1.5, rect.width() * 0.07), Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(cross.topLeft(), cross.bottomRight());
            painter.drawLine(cross.topRight(), cross.bottomLeft());
        }
        // Last, so the marks above never hide which module this is.
        paintModuleNumber(painter, rect, orientation, id, failed ? kFailedGrey : moduleColor(id));
    }
    if (!scene.fileProblems)
        return;
    for (GridCell cell : *scene.fileProblems) {
        const QRectF rect = layout.cellRect(cell).adjusted(inset, inset, -inset, -inset);
        painter.setPen(QPen(kFileProblemOrange, std::max(2.0, layout.cell() * 0.05), Qt::DashLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawRoundedRect(rect, 4, 4);
        QFont font = painter.font();
        font.setBold(true);
        font.setPixelSize(std::max(8, static_cast<int>(rect.height() * 0.5)));
        painter.setFont(font);
        painter.setPen(kFileProblemOrange);
        painter.drawText(rect, Qt::AlignCenter, QStringLiteral("?"));
    }
}

void paintCursor(QPainter &painter, const GridLayout &layout, const EditorScene &scene, const QPalette &palette)
{
    if (!scene.current || !layout.frame().contains(*scene.current))
        return;
    const QRectF rect = layout.cellRect(*scene.current);
    const bool occupied = scene.cells->count(*scene.current) > 0;
    if (scene.preview) {
        if (scene.brush && !occupied) {
            // A faint picture of what a click places.
            const double inset = insetOf(layout);
            painter.setOpacity(0.35);
            paintModule(painter, rect.adjusted(inset, inset, -inset, -inset), *scene.brush, 0);
            painter.setOpacity(1.0);
        } else if (!scene.brush && occupied) {
            painter.fillRect(rect, QColor(220, 40, 40, 70));
        }
    }
    painter.setPen(QPen(palette.color(QPalette::Highlight), std::max(2.0, layout.cell() * 0.06)));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(rect.adjusted(1, 1, -1, -1));
}

void paintLegend(QPainter &painter, const QRectF &area, const QPalette &palette)
{
    // +x is forward, +y towards the first row (docs/robot-format.md).
    painter.setPen(palette.color(QPalette::Text));
    const QPointF base(area.left() + 10, area.bottom() - 10);
    painter.drawLine(base, base + QPointF(22, 0));
    painter.drawLine(base, base - QPointF(0, 22));
    QFont font = painter.font();
    font.setBold(false);
    font.setPixelSize(11);
    painter.setFont(font);
    painter.drawText(base + QPointF(25, 4), QStringLiteral("x"));
    painter.drawText(base - QPointF(3, 25), QStringLiteral("y"));
}

} // namespace

double moduleSquareSide(const GridLayout &layout)
{
    return layout.cell() - 2 * insetOf(layout);
}

void paintEditorGrid(QPainter &painter, const QRectF &area, const GridLayout &layout, const EditorScene &scene,
                     const QPalette &palette)
{
    static const GridCells kNoCells;
    EditorScene shown = scene;
    if (!shown.cells)
        shown.cells = &kNoCells;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(area, palette.color(QPalette::Base));
    painter.setClipRect(area);
    paintCells(painter, layout, shown, palette);
    paintModules(painter, layout, shown);
    paintCursor(painter, layout, shown, palette);
    paintLegend(painter, area, palette);
    painter.restore();
}

} // namespace loco
