// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizationform.h"

#include "methodform.h"
#include "physicsform.h"
#include "qtstring.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace loco {

namespace {

constexpr double kThesisTrueEvaluationFloor = 0.6; // P'_E (thesis 4.2.1, 4.2.2)

bool usesFitnessEstimation(const QString &method)
{
    return method.startsWith(QLatin1String("fe-"));
}

int comboIndexOf(const QComboBox *combo, const QString &data)
{
    return std::max(0, combo->findData(data));
}

} // namespace

OptimizationForm::OptimizationForm(QWidget *parent) : QWidget(parent)
{
    auto *form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    const auto label = [this] { return new QLabel(this); };
    m_labels = Labels{label(), label(), label(), label(), label(), label(), label(), label(),
                      label(), label(), label(), label(), label(), label(), label()};

    m_robotLabel = new QLabel(this);
    m_robotLabel->setWordWrap(true);
    m_robotLabel->setObjectName(QStringLiteral("robotLabel"));
    form->addRow(m_labels.robot, m_robotLabel);

    addSearchRows(form);
    addRunRows(form);
    addTrainingRows(form);
    addCheckpointRow(form);
    m_methodForm = new MethodForm(this);
    form->addRow(m_methodForm);
    m_physics = new PhysicsForm(this);
    form->addRow(m_physics);
    connect(m_physics, &PhysicsForm::changed, this, &OptimizationForm::notify);
    connect(m_methodForm, &MethodForm::edited, this, &OptimizationForm::notify);

    connectFields();
    m_method->setCurrentIndex(comboIndexOf(m_method, qs(kDefaultMethod)));
    retranslate();
    updateMethodDependentFields();
    refreshDefaultRMin();
}

// CPG, method, starting points, mirror sharing, task.
void OptimizationForm::addSearchRows(QFormLayout *form)
{
    m_cpg = new QComboBox(this);
    m_cpg->setObjectName(QStringLiteral("cpgCombo"));
    for (const CpgKind k : kCpgKinds)
        m_cpg->addItem(QString(), qs(cpgKindName(k)));
    form->addRow(m_labels.cpg, m_cpg);

    m_method = new QComboBox(this);
    m_method->setObjectName(QStringLiteral("methodCombo"));
    for (const std::string_view m : kMethods)
        m_method->addItem(QString(), qs(m));
    form->addRow(m_labels.method, m_method);

    m_starts = new QComboBox(this);
    m_starts->setObjectName(QStringLiteral("startsCombo"));
    m_starts->addItem(QString(), QStringLiteral("structured"));
    m_starts->addItem(QString(), QStringLiteral("random"));
    m_starts->setCurrentIndex(kDefaultStructuredStarts ? 0 : 1);
    form->addRow(m_labels.starts, m_starts);

    m_mirror = new QCheckBox(this);
    m_mirror->setObjectName(QStringLiteral("mirrorCheck"));
    form->addRow(QString(), m_mirror);

    m_task = new QComboBox(this);
    m_task->setObjectName(QStringLiteral("taskCombo"));
    for (const Task t : {Task::Forward, Task::Backward, Task::RotateLeft, Task::RotateRight})
        m_task->addItem(QString(), qs(taskName(t)));
    form->addRow(m_labels.task, m_task);
}

// Budget, evaluation time, seed, threads.
void OptimizationForm::addRunRows(QFormLayout *form)
{
    m_budgetKind = new QComboBox(this);
    m_budgetKind->setObjectName(QStringLiteral("budgetKindCombo"));
    m_budgetKind->addItem(QString(), QStringLiteral("iterations"));
    m_budgetKind->addItem(QString(), QStringLiteral("evaluations"));
    m_budgetKind->addItem(QString(), QStringLiteral("minutes"));
    m_budget = new QSpinBox(this);
    m_budget->setObjectName(QStringLiteral("budgetSpin"));
    m_budget->setRange(1, 1000000);
    m_budget->setValue(m_budgetValues[0]);
    auto *budgetRow = new QHBoxLayout;
    budgetRow->addWidget(m_budget, 1);
    budgetRow->addWidget(m_budgetKind);
    form->addRow(m_labels.budget, budgetRow);

    m_seconds = new QDoubleSpinBox(this);
    m_seconds->setObjectName(QStringLiteral("secondsSpin"));
    m_seconds->setRange(0.1, 600);
    m_seconds->setDecimals(1);
    m_seconds->setValue(10.0); // thesis 4.2: 10 s per evaluation
    form->addRow(m_labels.seconds, m_seconds);

    m_seed = new QSpinBox(this);
    m_seed->setObjectName(QStringLiteral("seedSpin"));
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(1);
    form->addRow(m_labels.seed, m_seed);

    m_repeats = new QSpinBox(this);
    m_repeats->setObjectName(QStringLiteral("repeatsSpin"));
    m_repeats->setRange(1, 100);
    m_repeats->setValue(1);
    form->addRow(m_labels.repeats, m_repeats);

    m_threads = new QSpinBox(this);
    m_threads->setObjectName(QStringLiteral("threadsSpin"));
    m_threads->setRange(0, 256);
    m_threads->setValue(0);
    form->addRow(m_labels.threads, m_threads);
}

// Fitness estimation's r_min and P'_E, failure training and its aggregate.
void OptimizationForm::addTrainingRows(QFormLayout *form)
{
    m_rMin = new QDoubleSpinBox(this);
    m_rMin->setObjectName(QStringLiteral("rMinSpin"));
    m_rMin->setRange(0, 1);
    m_rMin->setDecimals(2);
    m_rMin->setSingleStep(0.05);
    form->addRow(m_labels.rMin, m_rMin);

    m_floor = new QDoubleSpinBox(this);
    m_floor->setObjectName(QStringLiteral("floorSpin"));
    m_floor->setRange(0, 1);
    m_floor->setDecimals(2);
    m_floor->setSingleStep(0.05);
    m_floor->setValue(kThesisTrueEvaluationFloor);
    form->addRow(m_labels.floor, m_floor);

    m_failures = new QComboBox(this);
    m_failures->setObjectName(QStringLiteral("failuresCombo"));
    m_failures->setEditable(true); // other K and N can be typed: "random:2:5"
    m_failures->setInsertPolicy(QComboBox::NoInsert);
    m_failures->addItems({QStringLiteral("none"), QStringLiteral("all:1"), QStringLiteral("random:1:2"),
                          QStringLiteral("worst:1:2"), QStringLiteral("all:2"), QStringLiteral("random:2:5")});
    m_scenarioLabel = new QLabel(this);
    m_scenarioLabel->setWordWrap(true);
    m_clearScenarios = new QToolButton(this);
    auto *failureRow = new QVBoxLayout;
    failureRow->addWidget(m_failures);
    auto *scenarioRow = new QHBoxLayout;
    scenarioRow->addWidget(m_scenarioLabel, 1);
    scenarioRow->addWidget(m_clearScenarios);
    failureRow->addLayout(scenarioRow);
    form->addRow(m_labels.failures, failureRow);

    m_aggregate = new QComboBox(this);
    m_aggregate->setObjectName(QStringLiteral("aggregateCombo"));
    for (const auto a : {FailureTraining::Aggregate::Sum, FailureTraining::Aggregate::Mean, FailureTraining::Aggregate::Min})
        m_aggregate->addItem(QString(), qs(aggregateName(a)));
    form->addRow(m_labels.aggregate, m_aggregate);
}

void OptimizationForm::addCheckpointRow(QFormLayout *form)
{
    m_checkpoint = new QLineEdit(this);
    m_checkpoint->setObjectName(QStringLiteral("checkpointEdit"));
    m_checkpoint->setClearButtonEnabled(true);
    m_browseCheckpoint = new QToolButton(this);
    m_browseCheckpoint->setText(QStringLiteral("…"));
    auto *checkpointRow = new QHBoxLayout;
    checkpointRow->addWidget(m_checkpoint, 1);
    checkpointRow->addWidget(m_browseCheckpoint);
    form->addRow(m_labels.checkpoint, checkpointRow);
}

void OptimizationForm::notify(const QString &field)
{
    if (!m_applying)
        Q_EMIT edited(field);
}

// What follows a change of one field in the others, and which field a
// user's change edited.
void OptimizationForm::connectFields()
{
    connect(m_browseCheckpoint, &QToolButton::clicked, this, &OptimizationForm::browseCheckpoint);
    connect(m_clearScenarios, &QToolButton::clicked, this, [this] {
        clearTrainingScenarios();
        notify(QStringLiteral("scenarios"));
    });
    connect(m_starts, &QComboBox::currentIndexChanged, this, [this] {
        updateMethodDependentFields();
        notify(QStringLiteral("starts"));
    });
    connect(m_method, &QComboBox::currentIndexChanged, this, [this] {
        updateMethodDependentFields();
        refreshDefaultRMin();
        notify(QStringLiteral("method"));
    });
    connect(m_cpg, &QComboBox::currentIndexChanged, this, [this] {
        refreshDefaultRMin();
        updateMethodDependentFields();
        notify(QStringLiteral("cpg"));
    });
    connect(m_mirror, &QCheckBox::toggled, this, [this] { notify(QStringLiteral("sharing")); });
    connect(m_task, &QComboBox::currentIndexChanged, this, [this] { notify(QStringLiteral("task")); });
    connect(m_failures, &QComboBox::currentTextChanged, this, [this] {
        updateMethodDependentFields();
        notify(QStringLiteral("failures"));
    });
    connect(m_aggregate, &QComboBox::currentIndexChanged, this, [this] { notify(QStringLiteral("aggregate")); });
    connect(m_budgetKind, &QComboBox::currentIndexChanged, this, [this](int index) {
        // Each kind keeps its own value and range.
        m_budgetValues[m_budgetShown] = m_budget->value();
        showBudget(index, m_budgetValues[index]);
        retranslate();
        notify(QStringLiteral("budget"));
    });
    connect(m_budget, &QSpinBox::valueChanged, this, [this] { notify(QStringLiteral("budget")); });
    connect(m_seconds, &QDoubleSpinBox::valueChanged, this, [this] { notify(QStringLiteral("seconds")); });
    connect(m_seed, &QSpinBox::valueChanged, this, [this] { notify(QStringLiteral("seed")); });
    connect(m_repeats, &QSpinBox::valueChanged, this, [this] { notify(QStringLiteral("repeats")); });
    connect(m_threads, &QSpinBox::valueChanged, this, [this] { notify(QStringLiteral("threads")); });
    connect(m_rMin, &QDoubleSpinBox::valueChanged, this, [this] {
        if (m_updatingForm)
            return; // Table 4.1's value shown, not an edit
        m_rMinEdited = true; // from now on the user's value, not Table 4.1's
        notify(QStringLiteral("r_min"));
    });
    connect(m_floor, &QDoubleSpinBox::valueChanged, this, [this] {
        if (m_updatingForm)
            return;
        m_floorEdited = true;
        notify(QStringLiteral("true_evaluation_floor"));
    });
    connect(m_checkpoint, &QLineEdit::textChanged, this, [this] { notify(QStringLiteral("checkpoint")); });
}

void OptimizationForm::retranslate()
{
    m_labels.robot->setText(tr("Robot:"));
    m_labels.cpg->setText(tr("&CPG:"));
    m_labels.cpg->setBuddy(m_cpg);
    m_labels.method->setText(tr("&Method:"));
    m_labels.method->setBuddy(m_method);
    m_labels.starts->setText(tr("Start &from:"));
    m_labels.starts->setBuddy(m_starts);
    m_labels.task->setText(tr("&Task:"));
    m_labels.task->setBuddy(m_task);
    m_labels.budget->setText(tr("&Budget:"));
    m_labels.budget->setBuddy(m_budget);
    m_labels.seconds->setText(tr("&Evaluation time:"));
    m_labels.seconds->setBuddy(m_seconds);
    m_labels.seed->setText(tr("S&eed:"));
    m_labels.seed->setBuddy(m_seed);
    m_labels.repeats->setText(tr("Re&peats:"));
    m_labels.repeats->setBuddy(m_repeats);
    m_labels.threads->setText(tr("T&hreads:"));
    m_labels.threads->setBuddy(m_threads);
    m_labels.rMin->setText(tr("&Reliability threshold r_min:"));
    m_labels.rMin->setBuddy(m_rMin);
    m_labels.floor->setText(tr("True evaluation share &P'_E:"));
    m_labels.floor->setBuddy(m_floor);
    m_labels.failures->setText(tr("&Failure training:"));
    m_labels.failures->setBuddy(m_failures);
    m_labels.aggregate->setText(tr("&Aggregate:"));
    m_labels.aggregate->setBuddy(m_aggregate);
    m_labels.checkpoint->setText(tr("Check&point file:"));
    m_labels.checkpoint->setBuddy(m_checkpoint);

    m_cpg->setItemText(0, tr("Sine"));
    m_cpg->setItemText(1, tr("Nonlinear oscillator"));
    m_cpg->setItemText(2, tr("Nonlinear with feedback"));
    m_cpg->setItemText(3, tr("Nonlinear, two-sided output"));
    m_cpg->setToolTip(tr("The central pattern generator whose parameters are tuned"));
    m_method->setItemText(0, tr("PSO"));
    m_method->setItemText(1, tr("FE-PSO (fitness estimation)"));
    m_method->setItemText(2, tr("GA (UNDX)"));
    m_method->setItemText(3, tr("FE-GA (fitness estimation)"));
    m_method->setItemText(4, tr("CMA-ES"));
    m_method->setItemText(5, tr("Hybrid PSO → GA"));
    m_method->setToolTip(tr("The optimization method, with the thesis's settings; CMA-ES is the default (docs/gaits.md)"));
    m_mirror->setText(tr("Mirrored modules share f and A"));
    m_mirror->setToolTip(tr("Sine CPG: modules that mirror each other across the robot's long axis get one frequency "
                            "and amplitude, their phases one common offset; fewer parameters to search"));
    m_starts->setItemText(0, tr("Travelling waves (best of 12)"));
    m_starts->setItemText(1, tr("Centre of the parameter box"));
    m_starts->setToolTip(tr("CMA-ES: search from the best of twelve travelling waves along the robot, or from the "
                            "middle of every parameter's range"));
    m_task->setItemText(0, tr("Move forward"));
    m_task->setItemText(1, tr("Move backward"));
    m_task->setItemText(2, tr("Rotate left"));
    m_task->setItemText(3, tr("Rotate right"));
    m_budgetKind->setItemText(0, tr("iterations"));
    m_budgetKind->setItemText(1, tr("true evaluations"));
    m_budgetKind->setItemText(2, tr("minutes"));
    m_budget->setToolTip(m_budgetKind->currentIndex() == 0   ? tr("Iterations to run")
                         : m_budgetKind->currentIndex() == 1 ? tr("Run until this many simulations (true evaluations) have been spent")
                                                             : tr("Run for about this many minutes of wall-clock time; the "
                                                                  "result records the iterations reached"));
    m_seconds->setSuffix(tr(" s"));
    m_seconds->setToolTip(tr("Simulated seconds per evaluation"));
    m_seed->setToolTip(tr("Same seed and settings give the same result, whatever the thread count"));
    m_repeats->setSpecialValueText(tr("1 (one run)"));
    m_repeats->setSuffix(tr(" runs"));
    m_repeats->setToolTip(tr("Run these settings with seeds S, S+1, … one after another; the progress plot shows their "
                             "median and quartile band, and the best run's gait is added"));
    m_threads->setSpecialValueText(tr("All cores"));
    m_threads->setToolTip(tr("Simulations run in parallel on this many threads"));
    m_rMin->setToolTip(tr("FE-PSO / FE-GA: estimates less reliable than this are evaluated truly "
                          "(default: thesis Table 4.1 for this robot and CPG)"));
    m_floor->setToolTip(tr("FE-PSO / FE-GA: share of candidates evaluated truly regardless (thesis: 0.6)"));
    m_failures->setToolTip(tr("none: the healthy robot; all:K every combination of at most K stuck modules; "
                              "random:K:N N of them drawn each iteration; worst:K:N the N worst for the current best"));
    m_aggregate->setItemText(0, tr("Sum (thesis)"));
    m_aggregate->setItemText(1, tr("Mean"));
    m_aggregate->setItemText(2, tr("Worst scenario"));
    m_aggregate->setToolTip(tr("How a candidate's fitness is combined over the training scenarios"));
    m_clearScenarios->setText(tr("Use mode"));
    m_clearScenarios->setToolTip(tr("Forget the failure panel's scenarios and train with the mode above"));
    m_checkpoint->setPlaceholderText(tr("none"));
    m_checkpoint->setToolTip(tr("Save the whole state here after every iteration, to continue after a pause or a crash"));
    m_browseCheckpoint->setToolTip(tr("Choose the checkpoint file"));

    updateMethodDependentFields();
}

void OptimizationForm::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void OptimizationForm::setRobot(const QString &name, const QString &description)
{
    m_robotName = name;
    m_robotLabel->setText(description);
    refreshDefaultRMin();
}

OptimizationRequest OptimizationForm::settings() const
{
    OptimizationRequest s;
    s.kind = cpgKindFromName(m_cpg->currentData().toString().toStdString()).value_or(CpgKind::Sine);
    s.method = m_method->currentData().toString().toStdString();
    s.task = taskFromName(m_task->currentData().toString().toStdString()).value_or(Task::Forward);
    const int budgetKind = m_budgetKind->currentIndex();
    s.iterations = budgetKind == 0 ? m_budget->value() : 0;
    s.evaluations = budgetKind == 1 ? m_budget->value() : 0;
    s.minutes = budgetKind == 2 ? m_budget->value() : 0;
    s.seconds = m_seconds->value();
    s.seed = static_cast<std::uint64_t>(m_seed->value());
    s.threads = m_threads->value();
    const bool fe = usesFitnessEstimation(m_method->currentData().toString());
    // Untouched fields stay defaults, so Table 4.1 follows the robot and CPG.
    if (fe && m_rMinEdited)
        s.rMin = m_rMin->value();
    if (fe && m_floorEdited)
        s.trueEvaluationFloor = m_floor->value();
    s.failures = m_failures->currentText().trimmed().toStdString();
    s.aggregate = aggregateFromName(m_aggregate->currentData().toString().toStdString()).value_or(FailureTraining::Aggregate::Sum);
    s.scenarios = m_scenarios;
    if (m_scenarios)
        s.scenarioSource = m_scenarioSource;
    s.structuredStarts = s.method == "cmaes" && m_starts->currentData().toString() == QLatin1String("structured");
    s.mirrorSharing = s.kind == CpgKind::Sine && m_mirror->isChecked();
    s.sim = m_physics->config();
    s.simRanges = m_physics->ranges();
    s.weights = m_physics->weights();
    s.coefficients = m_methodForm->coefficients();
    s.vmax = m_methodForm->vmax();
    return s;
}

OptimizerSettings OptimizationForm::values() const
{
    return {settings(), repeats(), checkpointPath(), m_physics->calibration()};
}

void OptimizationForm::setValues(const OptimizerSettings &values)
{
    const bool wasApplying = m_applying;
    m_applying = true;
    setSettings(values.request);
    m_repeats->setValue(values.repeats);
    m_checkpoint->setText(values.checkpointPath);
    m_physics->setCalibration(values.calibration);
    m_applying = wasApplying;
}

void OptimizationForm::setSettings(const OptimizationRequest &s)
{
    const bool wasApplying = m_applying;
    m_applying = true;
    m_updatingForm = true;
    m_cpg->setCurrentIndex(comboIndexOf(m_cpg, qs(cpgKindName(s.kind))));
    m_method->setCurrentIndex(comboIndexOf(m_method, QString::fromStdString(s.method)));
    m_task->setCurrentIndex(comboIndexOf(m_task, qs(taskName(s.task))));
    // The form shows one budget: iterations first, then evaluations, then minutes.
    if (s.evaluations > 0)
        m_budgetValues[1] = static_cast<int>(std::min(s.evaluations, 1000000000ll));
    if (s.minutes > 0)
        m_budgetValues[2] = static_cast<int>(std::clamp(std::ceil(s.minutes), 1.0, 100000.0));
    if (s.iterations > 0)
        m_budgetValues[0] = std::clamp(s.iterations, 1, 1000000);
    const int kind = s.iterations > 0 ? 0 : s.evaluations > 0 ? 1 : s.minutes > 0 ? 2 : 0;
    {
        const QSignalBlocker block(m_budgetKind);
        m_budgetKind->setCurrentIndex(kind);
    }
    showBudget(kind, m_budgetValues[kind]);
    m_seconds->setValue(s.seconds);
    m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(s.seed, std::numeric_limits<int>::max())));
    m_threads->setValue(s.threads);
    m_rMinEdited = s.rMin.has_value();
    if (s.rMin)
        m_rMin->setValue(*s.rMin);
    m_floorEdited = s.trueEvaluationFloor.has_value();
    m_floor->setValue(s.trueEvaluationFloor.value_or(kThesisTrueEvaluationFloor));
    m_failures->setCurrentText(QString::fromStdString(s.failures));
    m_aggregate->setCurrentIndex(comboIndexOf(m_aggregate, qs(aggregateName(s.aggregate))));
    m_scenarios = s.scenarios;
    m_scenarioSource = s.scenarioSource;
    m_physics->setValues(s.sim, s.weights);
    m_physics->setRanges(s.simRanges);
    m_methodForm->setValues(s.coefficients, s.vmax);
    m_mirror->setChecked(s.mirrorSharing);
    // A non-CMA-ES request says nothing about starts: keep the form's choice.
    if (s.method == "cmaes")
        m_starts->setCurrentIndex(s.structuredStarts ? 0 : 1);
    m_updatingForm = false;
    refreshDefaultRMin();
    updateMethodDependentFields();
    m_applying = wasApplying;
}

void OptimizationForm::showBudget(int kind, int value)
{
    static constexpr int kMaximum[3] = {1000000, 1000000000, 100000};
    const QSignalBlocker block(m_budget);
    m_budget->setRange(1, kMaximum[kind]);
    m_budget->setValue(value);
    m_budgetShown = kind;
}

void OptimizationForm::setTrainingScenarios(const std::vector<FailureScenario> &scenarios)
{
    m_scenarios = scenarios;
    m_scenarioSource = OptimizationRequest().scenarioSource;
    updateMethodDependentFields();
}

void OptimizationForm::clearTrainingScenarios()
{
    m_scenarios.reset();
    updateMethodDependentFields();
}

int OptimizationForm::repeats() const
{
    return m_repeats->value();
}

void OptimizationForm::setRepeats(int repeats)
{
    m_repeats->setValue(repeats);
}

void OptimizationForm::setCheckpointPath(const QString &path)
{
    m_checkpoint->setText(path);
}

QString OptimizationForm::checkpointPath() const
{
    return m_checkpoint->text().trimmed();
}

double OptimizationForm::defaultRMin() const
{
    const std::string method = m_method->currentData().toString().toStdString();
    const CpgKind kind = cpgKindFromName(m_cpg->currentData().toString().toStdString()).value_or(CpgKind::Sine);
    const std::string robot = m_robotName.toStdString();
    return thesisReliabilityThreshold(method, robot, kind).value_or(method == "fe-ga" ? 0.7 : 0.8);
}

void OptimizationForm::refreshDefaultRMin()
{
    if (m_rMinEdited)
        return;
    m_updatingForm = true;
    m_rMin->setValue(defaultRMin());
    m_updatingForm = false;
}

void OptimizationForm::updateMethodDependentFields()
{
    const bool fe = usesFitnessEstimation(m_method->currentData().toString());
    m_starts->setEnabled(m_method->currentData().toString() == QLatin1String("cmaes"));
    m_mirror->setEnabled(m_cpg->currentData().toString() == QLatin1String("sine"));
    m_rMin->setEnabled(fe);
    m_floor->setEnabled(fe);
    const std::string method = m_method->currentData().toString().toStdString();
    m_methodForm->setMethod(method, method == "cmaes" && m_starts->currentData().toString() == QLatin1String("structured"));
    const bool explicitScenarios = m_scenarios.has_value();
    // The panel's scenarios replace the spec: the combo would contradict them.
    m_failures->setVisible(!explicitScenarios);
    m_scenarioLabel->setVisible(explicitScenarios);
    m_clearScenarios->setVisible(explicitScenarios);
    if (explicitScenarios) {
        QStringList names;
        for (const FailureScenario &s : *m_scenarios)
            names << (s.isHealthy() ? tr("healthy") : QString::fromStdString(s.toString()));
        m_scenarioLabel->setText(tr("Training on %n scenario(s) from the failure panel: %1", nullptr,
                                    static_cast<int>(m_scenarios->size()))
                                     .arg(names.join(QStringLiteral("; "))));
    }
    m_aggregate->setEnabled(explicitScenarios || m_failures->currentText().trimmed() != QLatin1String("none"));
}

void OptimizationForm::browseCheckpoint()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Checkpoint file"), checkpointPath(),
                                                      tr("Checkpoints (*.ckpt);;All files (*)"));
    if (!path.isEmpty())
        m_checkpoint->setText(path);
}

} // namespace loco
