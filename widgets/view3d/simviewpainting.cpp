// SPDX-License-Identifier: GPL-3.0-or-later
#include "simview.h"

#include "modulepalette.h"
#include "modulepicker.h"
#include "taskarrow.h"

#include <QLocale>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <numbers>

// What the view draws over the rendered frame: the task arrow, the trails,
// the read-outs (HUD) and messages. The rest of SimView (simview.cpp) is
// the scene, the camera and the user's input.

namespace loco {

void SimView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    if (m_invalid) {
        painter.fillRect(rect(), palette().window());
        paintMessage(painter, message(), true);
        return;
    }
    if (m_frame.image.isNull()) {
        painter.fillRect(rect(), QColor(214, 224, 237)); // the renderer's horizon
        paintMessage(painter, m_problem.isEmpty() ? tr("Starting the simulation…") : m_problem, true);
        return;
    }
    painter.drawImage(rect(), m_frame.image);
    if (m_showNumbers)
        paintModuleNumbers(painter);
    const auto head = paintTaskArrow(painter, m_task, m_frame.snapshot, m_frame.camera, m_frame.image.size(),
                                    [picker = ModulePicker(m_frame, size())](double x, double y) {
                                        return picker.toWidget(x, y);
                                    });
    if (head) {
        QString label;
        switch (m_task) {
        case Task::Forward: label = tr("Forward"); break;
        case Task::Backward: label = tr("Backward"); break;
        case Task::RotateLeft: label = tr("Rotate left"); break;
        case Task::RotateRight: label = tr("Rotate right"); break;
        }
        // Beyond the tip, on whichever side the arrow points to.
        const QFontMetrics fm(font());
        const QPointF tip = head->p2();
        const double x = head->dx() < 0 ? tip.x() - 6 - fm.horizontalAdvance(label) : tip.x() + 6;
        painter.setPen(QColor(10, 45, 110));
        painter.drawText(QPointF(x, tip.y() + fm.ascent() / 2.0), label);
    }
    if (m_showMeasurements)
        paintTrail(painter);
    paintHud(painter);
    if (!m_problem.isEmpty())
        paintMessage(painter, m_problem, false);
}

// The centre's path on the ground since the loop started, and where it
// began; under it the chosen modules' paths in their colours, each
// labelled with its number where it ends.
void SimView::paintTrail(QPainter &painter) const
{
    const ModulePicker picker(m_frame, size());
    const int w = m_frame.image.width(), h = m_frame.image.height();
    const auto onGround = [&](const std::vector<Eigen::Vector3d> &trail) {
        QPolygonF line;
        for (const Eigen::Vector3d &p : trail)
            if (const auto q = m_frame.camera.project({p.x(), p.y(), 0.002}, w, h))
                line << picker.toWidget((*q)[0], (*q)[1]);
        return line;
    };
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    for (const int module : m_measurement.trackedModules()) {
        const QPolygonF line = onGround(m_measurement.moduleTrail(module));
        if (line.size() < 2)
            continue;
        const QColor colour = moduleColor(module).darker(115);
        painter.setPen(QPen(colour, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.drawPolyline(line);
        painter.setPen(colour.darker(160));
        painter.drawText(line.back() + QPointF(5, -5), QString::number(module));
    }
    const QPolygonF centre = onGround(m_measurement.trail());
    if (centre.size() >= 2) {
        painter.setPen(QPen(QColor(230, 110, 0), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.drawPolyline(centre);
        painter.setBrush(QColor(230, 110, 0));
        painter.drawEllipse(centre.front(), 4, 4);
    }
    painter.restore();
}

// Each module's number on a light disc at its projected centre, ringed in
// its colour: readable over any cube colour, a failed grey one included,
// and over the ground. The disc grows with the cube on the screen.
void SimView::paintModuleNumbers(QPainter &painter) const
{
    const ModulePicker picker(m_frame, size());
    int modules = 0;
    for (const BoxSnapshot &box : m_frame.snapshot.boxes)
        modules = std::max(modules, box.moduleId);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    QFont font = painter.font();
    font.setBold(true);
    for (int id = 1; id <= modules; ++id) {
        const auto centre = picker.centre(id);
        const auto outline = picker.outline(id);
        if (!centre || !outline)
            continue;
        const double cube = std::min(outline->width(), outline->height());
        const int pixels = std::clamp(static_cast<int>(cube * 0.22), 11, 17);
        font.setPixelSize(pixels);
        const QString text = QString::number(id);
        const QFontMetricsF fm(font);
        const double radius = std::max(fm.horizontalAdvance(text), fm.capHeight()) / 2 + pixels * 0.3;
        painter.setPen(QPen(moduleLineColor(id), std::max(1.5, pixels * 0.12)));
        painter.setBrush(QColor(255, 255, 255, 215));
        painter.drawEllipse(*centre, radius, radius);
        painter.setFont(font);
        painter.setPen(QColor(20, 20, 20));
        painter.drawText(QRectF(centre->x() - radius, centre->y() - radius, 2 * radius, 2 * radius), Qt::AlignCenter, text);
    }
    painter.restore();
}

void SimView::paintHud(QPainter &painter) const
{
    const QLocale locale;
    QString status;
    if (!m_playing)
        status = tr("Paused");
    else if (m_speed == kAsFastAsPossible)
        status = tr("As fast as possible");
    else
        status = tr("%1× speed").arg(locale.toString(m_speed));
    QStringList lines{
        m_playingName,
        tr("t = %1 s · %2").arg(locale.toString(m_frame.snapshot.time, 'f', 2), status),
        tr("%1× real time · %2 fps").arg(locale.toString(m_realtimeFactor, 'f', 2),
                                         locale.toString(m_framesPerSecond, 'f', 0)),
    };
    if (m_showMeasurements && !m_measurement.isEmpty()) {
        // What Eq. 4.1 scores, with the thesis's weights, since the loop began.
        // No "-0.000": what rounds to zero reads as zero.
        const auto shown = [](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; };
        Motion m = m_measurement.motion();
        m.dx = shown(m.dx);
        m.dy = shown(m.dy);
        m.dheading = shown(m.dheading);
        const double module = m_scene ? m_scene->config.moduleSize : SimConfig().moduleSize;
        lines << tr("Δx %1 m = %2 module lengths · Δy %3 m")
                     .arg(locale.toString(m.dx, 'f', 3), locale.toString(m.dx / module, 'f', 2),
                          locale.toString(m.dy, 'f', 3))
              << tr("heading change %1 rad (%2°)")
                     .arg(locale.toString(m.dheading, 'f', 3), locale.toString(m.dheading * 180.0 / std::numbers::pi, 'f', 1))
              << tr("Eq. 4.1 so far: %1 (a = 1, b = 2, module lengths)")
                     .arg(locale.toString(taskFitness(m_task, m, FitnessWeights{}, module), 'f', 3))
              << tr("grid: fine lines 1 module length (%1 m), bold lines 1 m").arg(locale.toString(module));
    }
    const QFontMetrics fm(font());
    int textWidth = 0;
    for (const QString &line : lines)
        textWidth = std::max(textWidth, fm.horizontalAdvance(line));
    const QRect box(8, 8, textWidth + 16, fm.lineSpacing() * static_cast<int>(lines.size()) + 10);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 190));
    painter.drawRoundedRect(box, 5, 5);
    painter.setPen(QColor(30, 30, 30));
    for (int i = 0; i < lines.size(); ++i)
        painter.drawText(box.left() + 8, box.top() + 5 + fm.ascent() + i * fm.lineSpacing(), lines[i]);
    painter.restore();
}

void SimView::paintMessage(QPainter &painter, const QString &text, bool cover) const
{
    painter.save();
    const QRect area = rect().adjusted(24, 24, -24, -24);
    if (cover) {
        painter.setPen(palette().color(QPalette::WindowText));
        painter.drawText(area, Qt::AlignCenter | Qt::TextWordWrap, text);
    } else {
        // A banner along the bottom: the picture stays visible above it.
        const QFontMetrics fm(font());
        const QRect bounds = fm.boundingRect(area, Qt::AlignCenter | Qt::TextWordWrap, text);
        QRect banner(area.left(), area.bottom() - bounds.height() - 12, area.width(), bounds.height() + 12);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(150, 20, 20, 210));
        painter.drawRoundedRect(banner, 5, 5);
        painter.setPen(Qt::white);
        painter.drawText(banner, Qt::AlignCenter | Qt::TextWordWrap, text);
    }
    painter.restore();
}

} // namespace loco
