// SPDX-License-Identifier: GPL-3.0-or-later
#include "failurepanel.h"

#include "failurematrixjob.h"
#include "failuremapplot.h"
#include "failurematrixcsv.h"
#include "robotdiagnosisview.h"
#include "document/setfailurescommand.h"
#include "atomicfile.h"
#include "modulepalette.h"
#include "plot/plotexport.h"
#include "document/studiodocument.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <numbers>

namespace loco {

namespace {

constexpr int kValueColumn = 2;
constexpr int kStateColumn = 1;
constexpr int kRobotColumn = 3;
constexpr double kHalfPi = std::numbers::pi / 2;
// What cycleFailure and a fresh combo choice start from.
constexpr double kDefaultStuckAngle = 0.0; // the thesis's case
constexpr double kDefaultWeakFraction = 0.5;

const ModuleHealth kStates[] = {ModuleHealth::Healthy, ModuleHealth::Stuck, ModuleHealth::Limp, ModuleHealth::Weak};

int stateIndex(ModuleHealth health)
{
    return static_cast<int>(std::find(std::begin(kStates), std::end(kStates), health) - std::begin(kStates));
}

double defaultValue(ModuleHealth health)
{
    return health == ModuleHealth::Weak ? kDefaultWeakFraction : kDefaultStuckAngle;
}

} // namespace

FailurePanel::FailurePanel(StudioDocument *document, QWidget *parent) : QWidget(parent), m_document(document)
{
    m_table = new QTableWidget(0, 4, this);
    m_table->verticalHeader()->hide();
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    // Columns as wide as their headers and contents (shared equally, the
    // Czech "Robot reports" was cut in a narrow dock; the table scrolls).
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // Five modules' rows at least, on a short screen too (the dock scrolls).
    m_table->setMinimumHeight(m_table->horizontalHeader()->sizeHint().height()
                              + 5 * m_table->verticalHeader()->defaultSectionSize() + 2 * m_table->frameWidth());
    m_reset = new QPushButton(this);
    connect(m_reset, &QPushButton::clicked, this, &FailurePanel::resetAll);
    m_train = new QPushButton(this);
    connect(m_train, &QPushButton::clicked, this, &FailurePanel::requestTraining);
    m_buildLibrary = new QPushButton(this);
    connect(m_buildLibrary, &QPushButton::clicked, this, &FailurePanel::showLibraryDialog);
    m_diagnosis = new RobotDiagnosisView(document, this);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_reset);
    buttons->addStretch();
    buttons->addWidget(m_train);
    buttons->addWidget(m_buildLibrary);

    m_kLabel = new QLabel(this);
    m_k = new QSpinBox(this);
    m_k->setRange(1, 3);
    m_k->setValue(1);
    m_kLabel->setBuddy(m_k);
    m_secondsLabel = new QLabel(this);
    m_seconds = new QDoubleSpinBox(this);
    m_seconds->setRange(0, 600);
    m_seconds->setDecimals(1);
    m_seconds->setSingleStep(1);
    m_seconds->setValue(0);
    m_secondsLabel->setBuddy(m_seconds);
    m_allGaits = new QCheckBox(this);
    m_evaluate = new QPushButton(this);
    connect(m_evaluate, &QPushButton::clicked, this, [this] {
        if (isEvaluating())
            cancelEvaluation();
        else
            evaluateCombinations();
    });
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_plot = new FailureMapPlot(this);
    connect(m_plot, &FailureMapPlot::cellActivated, this, &FailurePanel::playScenario);
    m_export = new QPushButton(this);
    connect(m_export, &QPushButton::clicked, this, &FailurePanel::exportMatrix);

    auto *settings = new QHBoxLayout;
    settings->addWidget(m_kLabel);
    settings->addWidget(m_k);
    settings->addWidget(m_secondsLabel);
    settings->addWidget(m_seconds);
    settings->addWidget(m_allGaits);
    settings->addStretch();
    // The progress bar under the buttons: beside them, the row was wider
    // than the dock in Czech and cut the map's right edge off.
    auto *run = new QHBoxLayout;
    run->addWidget(m_evaluate);
    run->addStretch();
    run->addWidget(m_export);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_diagnosis);
    layout->addWidget(m_table, 1);
    layout->addLayout(buttons);
    layout->addLayout(settings);
    layout->addLayout(run);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(m_plot, 2);

    connect(m_document, &StudioDocument::organismChanged, this, [this] {
        // A matrix of another shape means nothing for this one.
        clearMatrix();
        rebuildRows();
    });
    connect(m_document, &StudioDocument::documentReplaced, this, &FailurePanel::clearMatrix);
    connect(m_document, &StudioDocument::failuresChanged, this, &FailurePanel::refreshRows);
    connect(m_document, &StudioDocument::gaitsChanged, this, &FailurePanel::updateButtons);
    connect(m_document, &StudioDocument::currentGaitChanged, this, &FailurePanel::updateButtons);
    connect(m_document, &StudioDocument::libraryChanged, this, &FailurePanel::showLibraryMap);
    retranslate();
    rebuildRows();
}

// The job's destructor cancels and joins before the widgets go away.
FailurePanel::~FailurePanel() = default;

int FailurePanel::maxFailed() const
{
    return m_k->value();
}

void FailurePanel::setMaxFailed(int k)
{
    m_k->setValue(k);
}

double FailurePanel::evaluationSeconds() const
{
    return m_seconds->value();
}

void FailurePanel::setEvaluationSeconds(double seconds)
{
    m_seconds->setValue(seconds);
}

bool FailurePanel::includesAllFittingGaits() const
{
    return m_allGaits->isChecked();
}

void FailurePanel::setIncludeAllFittingGaits(bool all)
{
    m_allGaits->setChecked(all);
}

void FailurePanel::setEvaluationThreads(int threads)
{
    m_threads = threads;
}

bool FailurePanel::isEvaluating() const
{
    return m_job && m_job->isRunning();
}

QComboBox *FailurePanel::stateEditor(int moduleId) const
{
    if (moduleId < 1 || moduleId > m_table->rowCount())
        return nullptr;
    return qobject_cast<QComboBox *>(m_table->cellWidget(moduleId - 1, kStateColumn));
}

QDoubleSpinBox *FailurePanel::valueEditor(int moduleId) const
{
    if (moduleId < 1 || moduleId > m_table->rowCount())
        return nullptr;
    return qobject_cast<QDoubleSpinBox *>(m_table->cellWidget(moduleId - 1, kValueColumn));
}

void FailurePanel::rebuildRows()
{
    const int m = m_document->organism() ? m_document->organism()->moduleCount() : 0;
    m_table->setRowCount(m);
    for (int row = 0; row < m; ++row) {
        const int id = row + 1;
        auto *item = new QTableWidgetItem(tr("Module %1").arg(id));
        item->setData(Qt::DecorationRole, moduleColor(id));
        item->setFlags(Qt::ItemIsEnabled);
        m_table->setItem(row, 0, item);

        auto *combo = new QComboBox(m_table);
        for (ModuleHealth h : kStates)
            combo->addItem(QString(), static_cast<int>(h));
        connect(combo, &QComboBox::currentIndexChanged, this, [this, id](int index) { stateEdited(id, index); });
        m_table->setCellWidget(row, kStateColumn, combo);

        auto *spin = new QDoubleSpinBox(m_table);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, id](double value) { valueEdited(id, value); });
        m_table->setCellWidget(row, kValueColumn, spin);

        auto *robot = new QTableWidgetItem;
        robot->setFlags(Qt::ItemIsEnabled);
        robot->setForeground(QColor(183, 28, 28));
        m_table->setItem(row, kRobotColumn, robot);
    }
    showRobotFaults();
    retranslate();
    refreshRows();
}

void FailurePanel::refreshRows()
{
    for (int id = 1; id <= m_table->rowCount(); ++id) {
        const ModuleFailure f = m_document->failures().failure(id);
        QComboBox *combo = stateEditor(id);
        QDoubleSpinBox *spin = valueEditor(id);
        const QSignalBlocker blockCombo(combo), blockSpin(spin);
        combo->setCurrentIndex(stateIndex(f.health));
        if (f.health == ModuleHealth::Weak) {
            spin->setRange(0, 1);
            spin->setDecimals(2);
            spin->setSingleStep(0.05);
            spin->setSuffix(QString());
        } else {
            // ±π/2: the hinge's stops.
            spin->setDecimals(3);
            spin->setRange(-kHalfPi, kHalfPi);
            spin->setSingleStep(0.05);
            spin->setSuffix(tr(" rad"));
        }
        const bool hasValue = f.health == ModuleHealth::Stuck || f.health == ModuleHealth::Weak;
        spin->setValue(hasValue ? f.value : 0.0);
        spin->setEnabled(hasValue);
    }
    updateButtons();
}

void FailurePanel::setModuleFailure(int moduleId, ModuleFailure failure)
{
    if (!m_document->organism() || moduleId < 1 || moduleId > m_document->organism()->moduleCount())
        return;
    // The spin box rounds its limits to its decimals; the model keeps them exact.
    if (failure.health == ModuleHealth::Stuck)
        failure.value = std::clamp(failure.value, -kHalfPi, kHalfPi);
    else if (failure.health == ModuleHealth::Weak)
        failure.value = std::clamp(failure.value, 0.0, 1.0);
    else
        failure.value = 0;
    const ModuleFailure before = m_document->failures().failure(moduleId);
    if (before == failure)
        return;
    FailureScenario scenario = m_document->failures();
    scenario.set(moduleId, failure);
    // Turning a value is one step per module; a new state is a step of its own.
    const bool valueOnly = before.health == failure.health && failure.health != ModuleHealth::Healthy;
    const ModuleHealth health = failure.health;
    const auto describe = [moduleId, health] {
        return health == ModuleHealth::Healthy ? tr("Make module %1 healthy").arg(moduleId)
                                               : tr("Mark module %1 %2").arg(moduleId).arg(stateName(health));
    };
    m_document->undoStack()->push(new SetFailuresCommand(m_document, scenario, describe, valueOnly ? moduleId : 0));
}

QString FailurePanel::stateName(ModuleHealth health)
{
    switch (health) {
    case ModuleHealth::Stuck: return tr("stuck");
    case ModuleHealth::Limp: return tr("limp");
    case ModuleHealth::Weak: return tr("weak");
    case ModuleHealth::Healthy: break;
    }
    return tr("healthy");
}

void FailurePanel::stateEdited(int moduleId, int comboIndex)
{
    if (comboIndex < 0 || comboIndex >= static_cast<int>(std::size(kStates)))
        return;
    const ModuleHealth health = kStates[comboIndex];
    if (health == m_document->failures().failure(moduleId).health)
        return;
    setModuleFailure(moduleId, {health, defaultValue(health)});
}

void FailurePanel::valueEdited(int moduleId, double value)
{
    const ModuleFailure current = m_document->failures().failure(moduleId);
    if (current.health == ModuleHealth::Stuck || current.health == ModuleHealth::Weak)
        setModuleFailure(moduleId, {current.health, value});
}

void FailurePanel::cycleFailure(int moduleId)
{
    switch (m_document->failures().failure(moduleId).health) {
    case ModuleHealth::Healthy: setModuleFailure(moduleId, {ModuleHealth::Stuck, kDefaultStuckAngle}); break;
    case ModuleHealth::Stuck: setModuleFailure(moduleId, {ModuleHealth::Limp, 0}); break;
    case ModuleHealth::Limp: setModuleFailure(moduleId, {ModuleHealth::Weak, kDefaultWeakFraction}); break;
    case ModuleHealth::Weak: setModuleFailure(moduleId, {}); break;
    }
}

void FailurePanel::resetAll()
{
    if (!m_document->failures().isHealthy())
        m_document->undoStack()->push(new SetFailuresCommand(m_document, {}, [] { return tr("Make every module healthy"); }));
}

bool FailurePanel::evaluateCombinations()
{
    if (isEvaluating())
        return false;
    const std::optional<Organism> &organism = m_document->organism();
    if (!organism || organism->isEmpty()) {
        showStatus([] { return tr("The robot is not valid; there is nothing to evaluate."); });
        return false;
    }
    FailureMatrixJob::Input input{*organism, {}, {}, m_k->value(), m_seconds->value(), m_threads};
    std::vector<int> gaitIndices;
    const int count = static_cast<int>(m_document->gaits().size());
    for (int i = 0; i < count; ++i) {
        const bool selected = m_allGaits->isChecked() || i == m_document->currentGait();
        if (selected && m_document->gaitFits(i)) {
            input.gaitNames.push_back(m_document->gaits()[static_cast<std::size_t>(i)].name);
            input.gaits.push_back(m_document->gaits()[static_cast<std::size_t>(i)].gait);
            gaitIndices.push_back(i);
        }
    }
    if (input.gaits.empty()) {
        // What the 3D view plays without a fitting gait.
        input.gaitNames.push_back(tr("travelling wave"));
        input.gaits.push_back(m_document->builtInWave()->gait); // with the document's physics
        gaitIndices.push_back(-1);
    }
    // Which columns give the gait table its worst and mean: gaits trained on
    // the healthy robot, scored over their own duration (a trained gait is
    // judged on its training scenarios instead).
    std::vector<QByteArray> recordFor;
    for (const Gait &gait : input.gaits)
        recordFor.push_back(!gait.training && (input.seconds <= 0 || input.seconds == gait.duration) ? gaitKey(gait)
                                                                                                      : QByteArray());

    m_job = std::make_unique<FailureMatrixJob>(std::move(input));
    connect(m_job.get(), &FailureMatrixJob::progress, this, [this](int done, int total) {
        m_progress->setRange(0, total);
        m_progress->setValue(done);
        Q_EMIT evaluationProgress(done, total);
    });
    connect(m_job.get(), &FailureMatrixJob::finished, this, [this, gaitIndices, recordFor] {
        m_matrix = m_job->result();
        m_matrixGaits = gaitIndices;
        for (std::size_t g = 0; g < recordFor.size() && g < m_matrix.fitness.size(); ++g)
            if (!recordFor[g].isEmpty())
                m_document->setScenarioFitness(recordFor[g], {ScenarioFitness::Source::FailureMap, m_matrix.scenarios,
                                                              m_matrix.fitness[g]});
        m_plot->setMatrix(m_matrix);
        m_showsLibrary = false;
        showStatus([count = m_matrix.scenarios.size()] {
            return tr("Scenarios per gait: %1. Framed: each gait's worst case. Click a cell to play it.").arg(count);
        });
        jobEnded();
        Q_EMIT evaluationFinished();
    });
    connect(m_job.get(), &FailureMatrixJob::cancelled, this, [this] {
        showStatus([] { return tr("Cancelled."); });
        jobEnded();
        Q_EMIT evaluationStopped();
    });
    connect(m_job.get(), &FailureMatrixJob::failed, this, [this](const QString &message) {
        showStatus([message] { return tr("Evaluation failed: %1").arg(message); });
        jobEnded();
        Q_EMIT evaluationStopped();
    });
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    showStatus([] { return tr("Evaluating…"); });
    if (!m_job->start())
        return false; // failed() has said why
    updateButtons();
    return true;
}

void FailurePanel::clearMatrix()
{
    abandonJob();
    m_matrix = {};
    m_matrixGaits.clear();
    m_plot->clearMatrix();
    m_showsLibrary = false;
    showStatus({});
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    showLibraryMap();
}

void FailurePanel::cancelEvaluation()
{
    if (m_job)
        m_job->cancel();
}

void FailurePanel::abandonJob()
{
    if (!m_job)
        return;
    // Its result is stale: stop listening and let it end without blocking
    // the GUI; as our child, it is still cancelled and joined if we go first.
    FailureMatrixJob *job = m_job.release();
    disconnect(job, nullptr, this, nullptr);
    job->setParent(this);
    job->cancel();
    if (!job->isRunning()) {
        job->deleteLater();
    } else {
        for (auto end : {&FailureMatrixJob::finished, &FailureMatrixJob::cancelled})
            connect(job, end, job, &QObject::deleteLater);
        connect(job, &FailureMatrixJob::failed, job, &QObject::deleteLater);
    }
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    showStatus({});
    updateButtons();
}

void FailurePanel::jobEnded()
{
    m_job->wait(); // the worker has posted its last word; reap the thread now
    updateButtons();
}

void FailurePanel::requestTraining()
{
    std::vector<FailureScenario> scenarios{FailureScenario()};
    if (!m_document->failures().isHealthy())
        scenarios.push_back(m_document->failures());
    Q_EMIT trainForScenariosRequested(scenarios);
}

void FailurePanel::setRobotFaults(const std::map<int, QString> &faults)
{
    m_robotFaults = faults;
    showRobotFaults();
}

void FailurePanel::showRobotFaults()
{
    for (int id = 1; id <= m_table->rowCount(); ++id) {
        const auto it = m_robotFaults.find(id);
        m_table->item(id - 1, kRobotColumn)->setText(it == m_robotFaults.end() ? QString() : it->second);
    }
}

void FailurePanel::updateButtons()
{
    const bool valid = m_document->organism().has_value();
    const bool running = isEvaluating();
    m_reset->setEnabled(!m_document->failures().isHealthy());
    m_train->setEnabled(valid && !m_document->failures().isHealthy());
    m_buildLibrary->setEnabled(valid);
    m_evaluate->setEnabled(valid || running);
    m_evaluate->setText(running ? tr("Cancel") : tr("Evaluate all combinations up to K"));
    m_k->setEnabled(!running);
    m_seconds->setEnabled(!running);
    m_allGaits->setEnabled(!running);
    m_export->setEnabled(!m_matrix.isEmpty());
}

void FailurePanel::exportMatrix()
{
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export failure map"), QString(),
        tr("PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV table (*.csv)"));
    if (path.isEmpty())
        return;
    const QString error = exportMatrixTo(path);
    if (!error.isEmpty())
        QMessageBox::warning(this, tr("Export failure map"), error);
}

QString FailurePanel::exportMatrixTo(const QString &path) const
{
    if (path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)) {
        if (const auto written = writeFileAtomically(path, failureMatrixCsv(m_matrix).toUtf8()); !written)
            return tr("Could not write %1: %2").arg(path, QString::fromStdString(written.error().message));
        return {};
    }
    if (!exportPlot(m_plot, path))
        return tr("Could not write %1 (PNG, SVG, PDF or CSV by its suffix).").arg(path);
    return {};
}

// A click on a map cell: that gait plays under that scenario in every view.
void FailurePanel::playScenario(int gait, int scenario)
{
    if (gait < 0 || gait >= static_cast<int>(m_matrixGaits.size()) || scenario < 0
        || scenario >= static_cast<int>(m_matrix.scenarios.size()))
        return;
    const int index = m_matrixGaits[static_cast<std::size_t>(gait)];
    const auto &gaits = m_document->gaits();
    // The gait list may have changed since the evaluation: match by name.
    if (index >= 0 && index < static_cast<int>(gaits.size())
        && gaits[static_cast<std::size_t>(index)].name == m_matrix.gaitNames[static_cast<std::size_t>(gait)])
        m_document->setCurrentGait(index);
    const FailureScenario &chosen = m_matrix.scenarios[static_cast<std::size_t>(scenario)];
    if (chosen != m_document->failures())
        m_document->undoStack()->push(new SetFailuresCommand(m_document, chosen, [chosen] {
            return tr("Play failure scenario %1").arg(FailureMapPlot::scenarioLabel(chosen));
        }));
    // A library map's cells set the scenario; the view plays the current gait.
    const QString gaitName = m_showsLibrary ? tr("the current gait") : m_matrix.gaitNames[static_cast<std::size_t>(gait)];
    showStatus([gaitName, chosen] { return tr("Playing %1 — %2.").arg(gaitName, FailureMapPlot::scenarioDescription(chosen)); });
}

void FailurePanel::showStatus(std::function<QString()> describe)
{
    m_describeStatus = std::move(describe);
    m_status->setText(m_describeStatus ? m_describeStatus() : QString());
}

void FailurePanel::retranslate()
{
    m_table->setHorizontalHeaderLabels({tr("Module"), tr("State"), tr("Value"), tr("Robot reports")});
    m_table->horizontalHeaderItem(kRobotColumn)->setToolTip(tr("What the connected robot says is wrong with the module"));
    for (int id = 1; id <= m_table->rowCount(); ++id) {
        m_table->item(id - 1, 0)->setText(tr("Module %1").arg(id));
        QComboBox *combo = stateEditor(id);
        combo->setItemText(0, tr("healthy"));
        combo->setItemText(1, tr("stuck"));
        combo->setItemText(2, tr("limp"));
        combo->setItemText(3, tr("weak"));
        QDoubleSpinBox *spin = valueEditor(id);
        spin->setToolTip(tr("Stuck: the angle the hinge is held at (rad, within ±π/2).\n"
                            "Weak: the fraction of the torque limit left (0..1)."));
        if (combo->currentIndex() != stateIndex(ModuleHealth::Weak))
            spin->setSuffix(tr(" rad"));
    }
    m_reset->setText(tr("Reset all"));
    m_reset->setToolTip(tr("Make every module healthy again."));
    m_train->setText(tr("Train for these failures"));
    m_train->setToolTip(tr("Optimize a gait for the healthy robot and the current failures together."));
    m_kLabel->setText(tr("&K:"));
    m_k->setToolTip(tr("At most this many modules stuck at 0 at once."));
    m_secondsLabel->setText(tr("&Seconds:"));
    m_seconds->setSpecialValueText(tr("gait's own"));
    m_seconds->setSuffix(tr(" s"));
    m_allGaits->setText(tr("All fitting gaits"));
    m_allGaits->setToolTip(tr("Evaluate every gait made for this robot, not only the current one."));
    m_export->setText(tr("Export…"));
    m_buildLibrary->setText(tr("Build gait library…"));
    m_buildLibrary->setToolTip(tr("Optimise one gait for every failure scenario, for the robot to switch to "
                                  "when it diagnoses one."));
    if (m_describeStatus)
        m_status->setText(m_describeStatus()); // said again in the new language
    updateButtons();
}

void FailurePanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace loco
