// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitlibrarydialog.h"

#include "gaitlibraryjob.h"
#include "document/setlibrarycommand.h"
#include "document/studiodocument.h"

#include <QCloseEvent>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <limits>

namespace loco {

namespace {

enum Column { ScenarioColumn = 0, EvaluationsColumn = 1, BestColumn = 2 };

// The robust gait and the final scoring come after the scenarios' rows.
constexpr int kExtraRows = 2;

} // namespace

GaitLibraryDialog::GaitLibraryDialog(StudioDocument *document, QWidget *parent) : QDialog(parent), m_document(document)
{
    m_failuresLabel = new QLabel(this);
    m_failures = new QComboBox(this);
    m_failures->addItem(QString(), QStringLiteral("single"));
    m_failures->addItem(QString(), QStringLiteral("pairs"));
    m_failuresLabel->setBuddy(m_failures);
    m_modesLabel = new QLabel(this);
    m_modes = new QLineEdit(QStringLiteral("stuck=0"), this);
    m_modesLabel->setBuddy(m_modes);
    m_evaluationsLabel = new QLabel(this);
    m_evaluations = new QSpinBox(this);
    m_evaluations->setRange(1, 1000000);
    m_evaluations->setValue(1000);
    m_evaluations->setSingleStep(100);
    m_evaluationsLabel->setBuddy(m_evaluations);
    m_seedLabel = new QLabel(this);
    m_seed = new QSpinBox(this);
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(document->settings().request.seed,
                                                              std::numeric_limits<int>::max())));
    m_seedLabel->setBuddy(m_seed);
    auto *form = new QFormLayout;
    form->addRow(m_failuresLabel, m_failures);
    form->addRow(m_modesLabel, m_modes);
    form->addRow(m_evaluationsLabel, m_evaluations);
    form->addRow(m_seedLabel, m_seed);

    m_table = new QTableWidget(0, 3, this);
    m_table->verticalHeader()->hide();
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_build = m_buttons->addButton(QString(), QDialogButtonBox::ActionRole);
    connect(m_build, &QPushButton::clicked, this, [this] {
        if (isBuilding())
            cancel();
        else
            build();
    });
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::close);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(m_buttons);

    // Another project: the build belongs to the old one.
    connect(m_document, &StudioDocument::documentReplaced, this, &GaitLibraryDialog::abandon);
    connect(m_document, &StudioDocument::libraryChanged, this, &GaitLibraryDialog::updateButtons);
    connect(m_document, &StudioDocument::organismChanged, this, &GaitLibraryDialog::updateButtons);
    resize(520, 460);
    retranslate();
}

// The job's destructor cancels and joins before the widgets go away.
GaitLibraryDialog::~GaitLibraryDialog() = default;

bool GaitLibraryDialog::settings(LibrarySettings &settings, QString *error) const
{
    const auto modes = parseFailureModes(m_modes->text().trimmed().toStdString());
    if (!modes) {
        if (error)
            *error = tr("Failure modes, column %1: %2")
                         .arg(modes.error().column)
                         .arg(QString::fromStdString(modes.error().message));
        return false;
    }
    const OptimizationRequest &request = m_document->settings().request;
    settings.failures = m_failures->currentData().toString().toStdString();
    settings.modes = *modes;
    settings.evaluationsPerScenario = m_evaluations->value();
    settings.seed = static_cast<std::uint64_t>(m_seed->value());
    // Sine whatever the Optimizer's CPG: the robot plays a library on its
    // modules' own oscillators and refuses other gaits in one.
    settings.kind = CpgKind::Sine;
    settings.task = request.task;
    settings.weights = request.weights;
    settings.sim = request.sim;
    settings.seconds = request.seconds;
    return true;
}

void GaitLibraryDialog::setPairs(bool pairs)
{
    m_failures->setCurrentIndex(pairs ? 1 : 0);
}

void GaitLibraryDialog::setModes(const QString &modes)
{
    m_modes->setText(modes);
}

void GaitLibraryDialog::setEvaluationsPerScenario(int evaluations)
{
    m_evaluations->setValue(evaluations);
}

void GaitLibraryDialog::setSeed(int seed)
{
    m_seed->setValue(seed);
}

void GaitLibraryDialog::setEvaluationThreads(int threads)
{
    m_threads = threads;
}

bool GaitLibraryDialog::isBuilding() const
{
    return m_job && m_job->isRunning();
}

QString GaitLibraryDialog::statusText() const
{
    return m_status->text();
}

bool GaitLibraryDialog::build()
{
    if (isBuilding())
        return false;
    const std::optional<Organism> &organism = m_document->organism();
    if (!organism || organism->isEmpty()) {
        showStatus([] { return tr("The robot is not valid; there is nothing to build a library for."); });
        return false;
    }
    GaitLibraryJob::Input input{*organism, {}, std::nullopt, m_threads};
    QString error;
    if (!settings(input.settings, &error)) {
        showStatus([error] { return error; });
        return false;
    }
    // A partial library of this robot and these settings: go on from it.
    if (m_document->libraryFits())
        input.resumeFrom = m_document->library();
    m_job = std::make_unique<GaitLibraryJob>(std::move(input));
    GaitLibraryJob *job = m_job.get();
    connect(job, &GaitLibraryJob::progress, this, &GaitLibraryDialog::showProgress);
    connect(job, &GaitLibraryJob::finished, this, [this, job] {
        const GaitLibrary library = job->result();
        const QString robot = QString::fromStdString(library.organismName);
        const int gaits = static_cast<int>(library.entries.size());
        m_document->undoStack()->push(new SetLibraryCommand(m_document, library, [robot, gaits] {
            return tr("Build a gait library for %1 (%n gait(s))", nullptr, gaits).arg(robot);
        }));
        m_progress->setValue(m_progress->maximum());
        showStatus([gaits] { return tr("Done: %n gait(s) in the library, stored in the project.", nullptr, gaits); });
        jobEnded();
        Q_EMIT buildFinished();
    });
    connect(job, &GaitLibraryJob::cancelled, this, [this, job] {
        // What was finished stays: a later build resumes from it.
        const std::optional<GaitLibrary> partial = job->partial();
        const int gaits = partial ? static_cast<int>(partial->entries.size()) : 0;
        const bool more = partial && (!m_document->library() || m_document->library()->entries.size() < partial->entries.size()
                                      || (partial->robust && !m_document->library()->robust));
        if (gaits > 0 && more)
            m_document->undoStack()->push(new SetLibraryCommand(m_document, partial, [gaits] {
                return tr("Keep a partial gait library (%n gait(s))", nullptr, gaits);
            }));
        showStatus([gaits] {
            return gaits > 0 ? tr("Cancelled. %n finished gait(s) kept in the project; Build resumes from them.", nullptr, gaits)
                             : tr("Cancelled before the first gait was finished.");
        });
        jobEnded();
        Q_EMIT buildStopped();
    });
    connect(job, &GaitLibraryJob::failed, this, [this](const QString &message) {
        showStatus([message] { return tr("The library could not be built: %1").arg(message); });
        jobEnded();
        Q_EMIT buildStopped();
    });
    fillRows(job->scenarios(), job->partial() ? &*job->partial() : nullptr);
    showStatus([] { return tr("Building…"); });
    if (!job->start())
        return false; // failed() has said why
    updateButtons();
    return true;
}

void GaitLibraryDialog::cancel()
{
    if (m_job)
        m_job->cancel();
}

void GaitLibraryDialog::fillRows(const std::vector<FailureScenario> &scenarios, const GaitLibrary *resumed)
{
    const int rows = static_cast<int>(scenarios.size()) + kExtraRows;
    m_table->setRowCount(rows);
    auto set = [this](int row, int column, const QString &text) {
        auto *item = m_table->item(row, column);
        if (!item)
            m_table->setItem(row, column, item = new QTableWidgetItem);
        item->setText(text);
        if (column != ScenarioColumn)
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    };
    for (int row = 0; row < rows; ++row) {
        const auto s = static_cast<std::size_t>(row);
        QString label;
        if (s < scenarios.size())
            label = scenarios[s].isHealthy() ? tr("healthy") : QString::fromStdString(scenarios[s].toString());
        else
            label = s == scenarios.size() ? tr("robust gait") : tr("scoring healthy and robust gaits");
        set(row, ScenarioColumn, label);
        const GaitLibraryEntry *kept = resumed && s < scenarios.size() ? resumed->find(scenarios[s]) : nullptr;
        set(row, EvaluationsColumn, kept ? tr("kept") : QString());
        set(row, BestColumn, kept && kept->gait.fitness ? QLocale().toString(*kept->gait.fitness, 'f', 3) : QString());
    }
    m_progress->setRange(0, rows);
    m_progress->setValue(0);
}

void GaitLibraryDialog::showProgress(const LibraryProgress &progress)
{
    const int row = progress.scenarioIndex;
    if (row < 0 || row >= m_table->rowCount())
        return;
    m_table->item(row, EvaluationsColumn)
        ->setText(tr("%1 / %2").arg(QLocale().toString(progress.evaluationsDone), QLocale().toString(progress.evaluationsTotal)));
    // The scoring unit has no best fitness of its own.
    if (row < m_table->rowCount() - 1)
        m_table->item(row, BestColumn)->setText(QLocale().toString(progress.bestFitness, 'f', 3));
    m_table->scrollToItem(m_table->item(row, ScenarioColumn));
    m_progress->setValue(row);
}

void GaitLibraryDialog::jobEnded()
{
    m_job->wait(); // the worker has posted its last word; reap the thread now
    updateButtons();
}

void GaitLibraryDialog::abandon()
{
    if (!m_job)
        return;
    disconnect(m_job.get(), nullptr, this, nullptr);
    m_job.reset(); // cancels and joins: the build polls between iterations
    m_table->setRowCount(0);
    m_progress->setValue(0);
    showStatus({});
    updateButtons();
}

void GaitLibraryDialog::closeEvent(QCloseEvent *event)
{
    // Closing is cancelling: what was finished is kept, as with Cancel.
    if (isBuilding())
        cancel();
    QDialog::closeEvent(event);
}

void GaitLibraryDialog::updateButtons()
{
    const bool building = isBuilding();
    m_failures->setEnabled(!building);
    m_modes->setEnabled(!building);
    m_evaluations->setEnabled(!building);
    m_seed->setEnabled(!building);
    m_build->setEnabled(building || m_document->organism().has_value());
    const bool resume = m_document->libraryFits() && !m_document->library()->robust;
    m_build->setText(building ? tr("Cancel") : resume ? tr("Resume") : tr("Build"));
}

void GaitLibraryDialog::showStatus(std::function<QString()> describe)
{
    m_describeStatus = std::move(describe);
    m_status->setText(m_describeStatus ? m_describeStatus() : QString());
}

void GaitLibraryDialog::retranslate()
{
    setWindowTitle(tr("Build gait library"));
    m_failuresLabel->setText(tr("&Failures:"));
    m_failures->setItemText(0, tr("every single failure"));
    m_failures->setItemText(1, tr("single failures and pairs"));
    m_modesLabel->setText(tr("&Modes:"));
    m_modes->setToolTip(tr("Failure modes, each tried on every module: stuck=ANGLE (rad), limp, weak=FRACTION; "
                           "comma-separated, e.g. stuck=0,limp."));
    m_evaluationsLabel->setText(tr("&Evaluations per scenario:"));
    m_evaluations->setToolTip(tr("True evaluations of the default method for each scenario's gait."));
    m_seedLabel->setText(tr("S&eed:"));
    m_table->setHorizontalHeaderLabels({tr("Scenario"), tr("Evaluations"), tr("Best fitness")});
    if (m_describeStatus)
        m_status->setText(m_describeStatus());
    updateButtons();
}

void GaitLibraryDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

} // namespace loco
