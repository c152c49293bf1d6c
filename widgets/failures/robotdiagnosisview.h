// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/messages.h"
#include "sim/failurescenario.h"

#include <QWidget>

#include <optional>

class QLabel;
class QPushButton;

namespace loco {

class StudioDocument;

// The connected robot's own failure diagnosis (telemetry 0x42), one line
// per diagnosed module ("Robot: module 3 stuck at 0.02 rad since 5.4 s"),
// and the one action that makes it the document's failure scenario
// (adoptRobotDiagnosis, an undo step). Hidden while no robot has said
// anything; cleared when the link ends.
class RobotDiagnosisView final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RobotDiagnosisView)

public:
    explicit RobotDiagnosisView(StudioDocument *document, QWidget *parent = nullptr);

    const std::optional<Diagnosis> &diagnosis() const { return m_diagnosis; }
    // The diagnosis as a failure scenario, values rounded to what the
    // failure editors show (a float's 0.0199999 is the robot's 0.02).
    static FailureScenario scenarioOf(const Diagnosis &diagnosis);
    // One line per diagnosed module, or the line of a robot that finds
    // nothing wrong; empty without a diagnosis.
    QString text() const;
    QPushButton *adoptButton() const { return m_adopt; }

public Q_SLOTS:
    void setDiagnosis(const loco::Diagnosis &diagnosis);
    void clear();
    // Makes the diagnosis the document's failure scenario (an undo step).
    void adopt();

protected:
    void changeEvent(QEvent *event) override;

private:
    void refresh();
    FailureScenario adoptable() const;
    static QString moduleLine(const DiagnosedModule &module);

    StudioDocument *m_document;
    QLabel *m_lines = nullptr;
    QPushButton *m_adopt = nullptr;
    std::optional<Diagnosis> m_diagnosis;
};

} // namespace loco
