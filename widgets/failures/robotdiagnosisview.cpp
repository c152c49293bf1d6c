// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotdiagnosisview.h"

#include "document/setfailurescommand.h"
#include "document/studiodocument.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>

#include <cmath>

namespace loco {

namespace {

// The failure editors' precision: stuck angles in mrad, weak fractions in %.
double rounded(double value, double step)
{
    return std::round(value / step) * step;
}

QString seconds(std::uint64_t us)
{
    return QLocale().toString(static_cast<double>(us) / 1e6, 'f', 1);
}

} // namespace

RobotDiagnosisView::RobotDiagnosisView(StudioDocument *document, QWidget *parent) : QWidget(parent), m_document(document)
{
    m_lines = new QLabel(this);
    m_lines->setWordWrap(true);
    m_lines->setTextFormat(Qt::PlainText);
    // The robot's words in the colour of the "Robot reports" column.
    m_lines->setStyleSheet(QStringLiteral("color: #b71c1c;"));
    m_adopt = new QPushButton(this);
    connect(m_adopt, &QPushButton::clicked, this, &RobotDiagnosisView::adopt);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_lines, 1);
    layout->addWidget(m_adopt, 0, Qt::AlignTop);
    connect(m_document, &StudioDocument::failuresChanged, this, &RobotDiagnosisView::refresh);
    connect(m_document, &StudioDocument::organismChanged, this, &RobotDiagnosisView::refresh);
    refresh();
}

FailureScenario RobotDiagnosisView::scenarioOf(const Diagnosis &diagnosis)
{
    FailureScenario scenario;
    for (const DiagnosedModule &m : diagnosis.modules) {
        const auto health = static_cast<ModuleHealth>(m.health);
        switch (health) {
        case ModuleHealth::Stuck: scenario.set(m.moduleId, {health, rounded(m.value, 0.001)}); break;
        case ModuleHealth::Weak: scenario.set(m.moduleId, {health, rounded(m.value, 0.01)}); break;
        case ModuleHealth::Limp: scenario.set(m.moduleId, {health, 0}); break;
        case ModuleHealth::Healthy: break; // a module the robot no longer doubts
        }
    }
    return scenario;
}

QString RobotDiagnosisView::moduleLine(const DiagnosedModule &m)
{
    switch (static_cast<ModuleHealth>(m.health)) {
    case ModuleHealth::Stuck:
        return tr("Robot: module %1 stuck at %2 rad since %3 s")
            .arg(m.moduleId)
            .arg(QLocale().toString(rounded(m.value, 0.001), 'g', 3))
            .arg(seconds(m.onsetUs));
    case ModuleHealth::Limp: return tr("Robot: module %1 limp since %2 s").arg(m.moduleId).arg(seconds(m.onsetUs));
    case ModuleHealth::Weak:
        return tr("Robot: module %1 weak (%2 % of its torque left) since %3 s")
            .arg(m.moduleId)
            .arg(qRound(m.value * 100))
            .arg(seconds(m.onsetUs));
    case ModuleHealth::Healthy: break;
    }
    return {};
}

QString RobotDiagnosisView::text() const
{
    if (!m_diagnosis)
        return {};
    QStringList lines;
    for (const DiagnosedModule &m : m_diagnosis->modules)
        if (const QString line = moduleLine(m); !line.isEmpty())
            lines << line;
    if (lines.isEmpty())
        return tr("Robot: every module follows its commands (robot time %1 s).").arg(seconds(m_diagnosis->robotTimeUs));
    return lines.join(QLatin1Char('\n'));
}

void RobotDiagnosisView::setDiagnosis(const Diagnosis &diagnosis)
{
    m_diagnosis = diagnosis;
    refresh();
}

void RobotDiagnosisView::clear()
{
    m_diagnosis.reset();
    refresh();
}

// What the document can take of the diagnosis: modules it has (a robot of
// another shape may report module numbers this organism does not have).
FailureScenario RobotDiagnosisView::adoptable() const
{
    FailureScenario scenario;
    if (!m_diagnosis || !m_document->organism())
        return scenario;
    const FailureScenario diagnosed = scenarioOf(*m_diagnosis);
    for (const auto &[id, failure] : diagnosed.failures())
        if (id <= m_document->organism()->moduleCount())
            scenario.set(id, failure);
    return scenario;
}

void RobotDiagnosisView::adopt()
{
    if (m_diagnosis && m_document->organism())
        adoptRobotDiagnosis(*m_document, adoptable());
}

void RobotDiagnosisView::refresh()
{
    setVisible(m_diagnosis.has_value());
    m_lines->setText(text());
    m_adopt->setText(tr("Use the robot's diagnosis"));
    m_adopt->setToolTip(tr("Make what the robot diagnosed the failures the view, the map and training play "
                           "(one undo step)."));
    // Nothing to do when the document already plays what the robot has.
    m_adopt->setEnabled(m_diagnosis && m_document->organism() && adoptable() != m_document->failures());
}

void RobotDiagnosisView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        refresh();
    QWidget::changeEvent(event);
}

} // namespace loco
