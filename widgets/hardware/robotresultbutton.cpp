// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotresultbutton.h"

#include "document/setrobotresultcommand.h"
#include "document/studiodocument.h"

#include <QEvent>
#include <QInputDialog>

#include <cmath>

namespace loco {

namespace {
constexpr double kLargestDistance = 1000.0; // m: beyond any robot's run, still a number a typo cannot exceed
} // namespace

RobotResultButton::RobotResultButton(StudioDocument *document, QWidget *parent)
    : QPushButton(parent), m_document(document)
{
    connect(this, &QPushButton::clicked, this, &RobotResultButton::ask);
    setEnabled(false);
    retranslate();
}

void RobotResultButton::setGait(const std::optional<Gait> &gait, const QString &name)
{
    m_gait = gait;
    m_name = name;
    setEnabled(m_gait.has_value());
}

bool RobotResultButton::record(double dx)
{
    if (!m_gait || !std::isfinite(dx))
        return false;
    const QString name = m_name;
    m_document->undoStack()->push(new SetRobotResultCommand(m_document, *m_gait, RobotResult{dx}, [name, dx] {
        return RobotResultButton::tr("Record the robot's Δx %1 m for “%2”").arg(dx, 0, 'f', 3).arg(name);
    }));
    return true;
}

void RobotResultButton::ask()
{
    if (!m_gait)
        return;
    double known = 0;
    if (const GaitResults *results = m_document->results(gaitKey(*m_gait)); results && results->robot)
        known = results->robot->dx;
    bool ok = false;
    const double dx = QInputDialog::getDouble(
        this, tr("Robot's result"),
        tr("How far did the robot go with “%1”, along its forward axis (m)?").arg(m_name), known, -kLargestDistance,
        kLargestDistance, 3, &ok);
    if (ok)
        record(dx);
}

void RobotResultButton::retranslate()
{
    setText(tr("Record robot's Δx…"));
    setToolTip(tr("After a run: enter how far the robot went; the Gaits dock shows it beside the simulated Δx"));
}

void RobotResultButton::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QPushButton::changeEvent(event);
}

} // namespace loco
