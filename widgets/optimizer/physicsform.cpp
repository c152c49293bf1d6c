// SPDX-License-Identifier: GPL-3.0-or-later
#include "physicsform.h"

#include "physicsrangesrow.h"

#include <QComboBox>
#include <QDateTime>
#include <QLocale>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>

#include <cmath>
#include <tuple>

namespace loco {

namespace {

constexpr double kMaxWeight = 1000; // the request's range for a and b

// The smallest allowed value when the range is open at its lower end.
double lowest(const SimConfigField &field, int decimals)
{
    return field.lowerOpen ? field.lower + std::pow(10.0, -decimals) : field.lower;
}

} // namespace

PhysicsForm::PhysicsForm(QWidget *parent) : QGroupBox(parent)
{
    setObjectName(QStringLiteral("physicsGroup"));
    auto *form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_calibrationLabel = new QLabel(this);
    m_calibrationLabel->setObjectName(QStringLiteral("calibrationLabel"));
    m_calibrationLabel->setWordWrap(true);
    m_calibrationLabel->setVisible(false);
    form->addRow(m_calibrationLabel);
    // Ranges come from the SimConfig table, so the form cannot accept what a run refuses.
    m_friction = addField(form, m_frictionLabel, "frictionSpin", simConfigField("friction"), 2, 0.1);
    m_torque = addField(form, m_torqueLabel, "torqueSpin", simConfigField("torque_limit"), 1, 1);
    m_gain = addField(form, m_gainLabel, "gainSpin", simConfigField("gain"), 1, 0.5);
    m_dt = addField(form, m_dtLabel, "dtSpin", simConfigField("dt"), 4, 0.001);
    m_solverLabel = new QLabel(this);
    m_solver = new QComboBox(this);
    m_solver->setObjectName(QStringLiteral("solverCombo"));
    m_solver->addItem(QString(), static_cast<int>(StepSolver::Step));
    m_solver->addItem(QString(), static_cast<int>(StepSolver::QuickStep));
    m_solverLabel->setBuddy(m_solver);
    form->addRow(m_solverLabel, m_solver);
    connect(m_solver, &QComboBox::currentIndexChanged, this, [this] { notify(QStringLiteral("sim.solver")); });
    m_rangesLabel = new QLabel(this);
    m_ranges = new PhysicsRangesRow(this);
    m_rangesLabel->setBuddy(m_ranges);
    form->addRow(m_rangesLabel, m_ranges);
    connect(m_ranges, &PhysicsRangesRow::changed, this, &PhysicsForm::notify);
    for (auto [spin, label, name, key] : {std::tuple{&m_weightA, &m_weightALabel, "weightASpin", "weights.a"},
                                          std::tuple{&m_weightB, &m_weightBLabel, "weightBSpin", "weights.b"}}) {
        *label = new QLabel(this);
        *spin = new QDoubleSpinBox(this);
        (*spin)->setObjectName(QLatin1String(name));
        (*spin)->setRange(0, kMaxWeight);
        (*spin)->setDecimals(2);
        (*spin)->setSingleStep(0.1);
        (*label)->setBuddy(*spin);
        form->addRow(*label, *spin);
        const QString field = QLatin1String(key);
        connect(*spin, &QDoubleSpinBox::valueChanged, this, [this, field] { notify(field); });
    }
    setValues(SimConfig(), FitnessWeights());
    retranslate();
}

QDoubleSpinBox *PhysicsForm::addField(QFormLayout *form, QLabel *&label, const char *objectName,
                                      const SimConfigField *field, int decimals, double step)
{
    label = new QLabel(this);
    auto *spin = new QDoubleSpinBox(this);
    spin->setObjectName(QLatin1String(objectName));
    spin->setDecimals(decimals);
    spin->setRange(lowest(*field, decimals), field->upper);
    spin->setSingleStep(step);
    label->setBuddy(spin);
    form->addRow(label, spin);
    const QString key = QStringLiteral("sim.") + QLatin1String(field->name);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, key] { notify(key); });
    return spin;
}

void PhysicsForm::notify(const QString &field)
{
    if (m_updating)
        return;
    showCalibration();
    Q_EMIT changed(field);
}

void PhysicsForm::setCalibration(const std::optional<PhysicsCalibration> &calibration)
{
    m_calibration = calibration;
    showCalibration();
}

void PhysicsForm::showCalibration()
{
    // Derived, never stored: an edit hides it, its undo shows it again.
    const bool calibrated = m_calibration && m_calibration->physics == config();
    m_calibrationLabel->setVisible(calibrated);
    if (calibrated) {
        const QDateTime when = QDateTime::fromString(m_calibration->date, Qt::ISODate);
        const QString date = when.isValid() ? QLocale().toString(when.date(), QLocale::ShortFormat) : m_calibration->date;
        m_calibrationLabel->setText(tr("Calibrated on robot %1, %2").arg(m_calibration->robot, date));
    }
}

SimConfig PhysicsForm::config() const
{
    SimConfig c = m_config;
    c.friction = m_friction->value();
    c.torqueLimit = m_torque->value();
    c.gain = m_gain->value();
    c.dt = m_dt->value();
    c.solver = static_cast<StepSolver>(m_solver->currentData().toInt());
    return c;
}

std::optional<PhysicsRanges> PhysicsForm::ranges() const
{
    return m_ranges->ranges();
}

void PhysicsForm::setRanges(const std::optional<PhysicsRanges> &ranges)
{
    m_ranges->setRanges(ranges);
}

FitnessWeights PhysicsForm::weights() const
{
    return {m_weightA->value(), m_weightB->value()};
}

void PhysicsForm::setValues(const SimConfig &config, const FitnessWeights &weights)
{
    m_updating = true;
    m_config = config;
    m_friction->setValue(config.friction);
    m_torque->setValue(config.torqueLimit);
    m_gain->setValue(config.gain);
    m_dt->setValue(config.dt);
    m_solver->setCurrentIndex(m_solver->findData(static_cast<int>(config.solver)));
    m_weightA->setValue(weights.a);
    m_weightB->setValue(weights.b);
    m_updating = false;
    showCalibration();
}

void PhysicsForm::retranslate()
{
    setTitle(tr("Physics and fitness"));
    showCalibration();
    m_frictionLabel->setText(tr("&Friction:"));
    m_friction->setToolTip(tr("Coulomb friction coefficient between modules and the ground (default 1)"));
    m_torqueLabel->setText(tr("Motor &torque limit:"));
    m_torque->setSuffix(tr(" N·m"));
    m_torque->setToolTip(tr("The most torque a hinge motor gives (default 16 N·m: holds five modules straight out)"));
    m_gainLabel->setText(tr("Motor &gain:"));
    m_gain->setSuffix(tr(" 1/s"));
    m_gain->setToolTip(tr("Hinge speed per radian of angle error (default 5)"));
    m_dtLabel->setText(tr("Time &step:"));
    m_dt->setSuffix(tr(" s"));
    m_dt->setToolTip(tr("Physics and CPG step (default 0.01 s); fitness is compared only at equal steps"));
    m_solverLabel->setText(tr("S&olver:"));
    m_solver->setItemText(0, tr("Exact (dWorldStep)"));
    m_solver->setItemText(1, tr("Fast, approximate (QuickStep)"));
    m_solver->setToolTip(tr("Exact is the default. QuickStep runs robots with many ground contacts 2-5 times "
                            "faster, but its gaits move differently and may not walk on the exact solver"));
    m_rangesLabel->setText(tr("Ph&ysics ranges:"));
    m_weightALabel->setText(tr("Distance weight &a:"));
    m_weightA->setToolTip(tr("Eq. 4.1: a rewards each module length moved (thesis: 1)"));
    m_weightBLabel->setText(tr("Heading weight &b:"));
    m_weightB->setToolTip(tr("Eq. 4.1: b penalises each radian of heading change (thesis: 2)"));
}

void PhysicsForm::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

} // namespace loco
