// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/physicscalibration.h"
#include "fitness/task.h"
#include "sim/physicsranges.h"
#include "sim/simconfig.h"

#include <QGroupBox>

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;

namespace loco {

class PhysicsRangesRow;

// The physics and fitness weights an optimization runs with, as a group of
// the Optimizer dock: friction, motor torque limit and gain, the time step,
// the solver (exact, or the opt-in fast QuickStep), the ranges to train
// across (PhysicsRangesRow) and Eq. 4.1's a and b.
// The other SimConfig values pass through unchanged.
class PhysicsForm final : public QGroupBox
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PhysicsForm)

public:
    explicit PhysicsForm(QWidget *parent = nullptr);

    SimConfig config() const;
    FitnessWeights weights() const;
    void setValues(const SimConfig &config, const FitnessWeights &weights);
    // The calibration that last set the physics: "Calibrated on robot X,
    // DATE" shows while the values shown are its physics.
    void setCalibration(const std::optional<PhysicsCalibration> &calibration);
    const std::optional<PhysicsCalibration> &calibration() const { return m_calibration; }
    QLabel *calibrationLabel() const { return m_calibrationLabel; }
    std::optional<PhysicsRanges> ranges() const;
    void setRanges(const std::optional<PhysicsRanges> &ranges); // does not emit changed()
    PhysicsRangesRow *rangesRow() const { return m_ranges; }

Q_SIGNALS:
    // The user changed a value (not emitted by setValues); `field` is its
    // key in the request's JSON: "sim.friction", "weights.b", ...
    void changed(const QString &field);

protected:
    void changeEvent(QEvent *event) override;

private:
    QDoubleSpinBox *addField(QFormLayout *form, QLabel *&label, const char *objectName, const SimConfigField *field,
                             int decimals, double step);
    void notify(const QString &field);
    void retranslate();
    void showCalibration();

    SimConfig m_config; // the values this form does not show
    std::optional<PhysicsCalibration> m_calibration;
    QLabel *m_calibrationLabel = nullptr;
    QLabel *m_frictionLabel = nullptr, *m_torqueLabel = nullptr, *m_gainLabel = nullptr, *m_dtLabel = nullptr,
           *m_solverLabel = nullptr, *m_rangesLabel = nullptr, *m_weightALabel = nullptr, *m_weightBLabel = nullptr;
    QComboBox *m_solver = nullptr;
    PhysicsRangesRow *m_ranges = nullptr;
    QDoubleSpinBox *m_friction = nullptr, *m_torque = nullptr, *m_gain = nullptr, *m_dt = nullptr,
                   *m_weightA = nullptr, *m_weightB = nullptr;
    bool m_updating = false;
};

} // namespace loco
