// SPDX-License-Identifier: GPL-3.0-or-later
#include "suggestshapesdialog.h"

#include "document/setshaperuncommand.h"
#include "document/shapedocument.h"
#include "editor/modulepainter.h"
#include "editor/orientationpalette.h"
#include "shapegallery.h"
#include "shapesearchjob.h"
#include "shapes/shapesearchjson.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace loco {

namespace {

constexpr int kMinModules = 2;
constexpr int kMaxModules = 12;
constexpr int kGlyphSize = 24;

} // namespace

SuggestShapesDialog::SuggestShapesDialog(StudioDocument *document, QWidget *parent) : QDialog(parent), m_document(document)
{
    m_modulesLabel = new QLabel(this);
    m_modules = new QSpinBox(this);
    m_modules->setRange(kMinModules, kMaxModules);
    const auto &organism = document->organism();
    m_modules->setValue(std::clamp(organism ? organism->moduleCount() : 5, kMinModules, kMaxModules));
    m_modulesLabel->setBuddy(m_modules);

    m_orientationsLabel = new QLabel(this);
    auto *glyphs = new QHBoxLayout;
    glyphs->setSpacing(2);
    for (std::size_t i = 0; i < m_orientationButtons.size(); ++i) {
        auto *button = new QToolButton(this);
        button->setCheckable(true);
        button->setChecked(true);
        // Left out is drawn faded, so the allowed set reads at a glance.
        const QPixmap glyph = orientationIcon(OrientationPalette::orientations()[i], kGlyphSize).pixmap(kGlyphSize);
        QPixmap faded(glyph.size());
        faded.fill(Qt::transparent);
        {
            QPainter painter(&faded);
            painter.setOpacity(0.3);
            painter.drawPixmap(0, 0, glyph);
        }
        QIcon icon;
        icon.addPixmap(glyph, QIcon::Normal, QIcon::On);
        icon.addPixmap(faded, QIcon::Normal, QIcon::Off);
        button->setIcon(icon);
        button->setIconSize(QSize(kGlyphSize, kGlyphSize));
        connect(button, &QToolButton::toggled, this, &SuggestShapesDialog::updateButtons);
        m_orientationButtons[i] = button;
        glyphs->addWidget(button);
    }
    m_pitchOnly = new QToolButton(this);
    m_allOrientations = new QToolButton(this);
    connect(m_pitchOnly, &QToolButton::clicked, this, [this] { setOrientations(OrientationSet::pitchOnly()); });
    connect(m_allOrientations, &QToolButton::clicked, this, [this] { setOrientations(OrientationSet::all()); });
    glyphs->addSpacing(6);
    glyphs->addWidget(m_pitchOnly);
    glyphs->addWidget(m_allOrientations);
    glyphs->addStretch(1);

    m_start = new QCheckBox(this);
    // The first parent has the candidates' count: starting from the robot
    // asks for shapes of its size.
    connect(m_start, &QCheckBox::toggled, this, [this](bool on) {
        if (on && m_document->organism())
            m_modules->setValue(std::clamp(m_document->organism()->moduleCount(), kMinModules, kMaxModules));
    });
    m_failuresLabel = new QLabel(this);
    m_failures = new QComboBox(this);
    for (int i = 0; i < 3; ++i)
        m_failures->addItem(QString());
    m_failuresLabel->setBuddy(m_failures);
    m_weightLabel = new QLabel(this);
    m_weight = new QDoubleSpinBox(this);
    m_weight->setRange(0, 1);
    m_weight->setSingleStep(0.1);
    m_weight->setDecimals(2);
    m_weight->setValue(0.5);
    m_weightLabel->setBuddy(m_weight);
    connect(m_failures, &QComboBox::currentIndexChanged, this, &SuggestShapesDialog::updateButtons);
    m_minutesLabel = new QLabel(this);
    m_minutes = new QDoubleSpinBox(this);
    m_minutes->setRange(0.5, 24 * 60);
    m_minutes->setDecimals(1);
    m_minutes->setValue(10);
    m_minutesLabel->setBuddy(m_minutes);
    m_seedLabel = new QLabel(this);
    m_seed = new QSpinBox(this);
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(document->settings().request.seed,
                                                              std::numeric_limits<int>::max())));
    m_seedLabel->setBuddy(m_seed);

    auto *form = new QFormLayout;
    form->addRow(m_modulesLabel, m_modules);
    form->addRow(m_orientationsLabel, glyphs);
    form->addRow(QString(), m_start);
    auto *failures = new QHBoxLayout;
    failures->addWidget(m_failures, 1);
    failures->addWidget(m_weightLabel);
    failures->addWidget(m_weight);
    form->addRow(m_failuresLabel, failures);
    form->addRow(m_minutesLabel, m_minutes);
    form->addRow(m_seedLabel, m_seed);

    m_gallery = new ShapeGallery(this);
    m_gallery->setMinimumHeight(2 * ShapeGallery::kThumbnailSize + 80);
    connect(m_gallery, &ShapeGallery::shapeActivated, this, &SuggestShapesDialog::openShape);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_run = m_buttons->addButton(QString(), QDialogButtonBox::ActionRole);
    connect(m_run, &QPushButton::clicked, this, [this] {
        if (isRunning())
            cancel();
        else
            start();
    });
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::close);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_gallery, 1);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(m_buttons);

    // Another project: the search belongs to the old one.
    connect(m_document, &StudioDocument::documentReplaced, this, [this] {
        abandon();
        showDocumentRun();
    });
    connect(m_document, &StudioDocument::shapeRunChanged, this, [this] {
        if (!isRunning())
            showDocumentRun();
    });
    connect(m_document, &StudioDocument::organismChanged, this, &SuggestShapesDialog::updateButtons);
    resize(640, 560);
    showDocumentRun();
    retranslate();
}

// The job's destructor cancels and joins before the widgets go away.
SuggestShapesDialog::~SuggestShapesDialog() = default;

OrientationSet SuggestShapesDialog::orientations() const
{
    OrientationSet allowed = OrientationSet::all();
    for (std::size_t i = 0; i < m_orientationButtons.size(); ++i)
        allowed.allow(OrientationPalette::orientations()[i], m_orientationButtons[i]->isChecked());
    return allowed;
}

bool SuggestShapesDialog::settings(ShapeSearchSettings &s, QString *error) const
{
    auto refuse = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    s = ShapeSearchSettings{};
    s.modules = m_modules->value();
    s.minModules = 0;
    s.orientations = orientations();
    if (s.orientations.count() == 0)
        return refuse(tr("Allow at least one module orientation."));
    if (m_start->isChecked()) {
        const auto &organism = m_document->organism();
        if (!organism || organism->isEmpty())
            return refuse(tr("Start from my shape: the robot is not valid yet."));
        // Every candidate has exactly the form's count, the first parent too.
        if (organism->moduleCount() != s.modules)
            return refuse(tr("Start from my shape: the robot has %n module(s), the search's shapes %1.", nullptr,
                             organism->moduleCount())
                              .arg(s.modules));
        for (const Module &m : organism->modules())
            if (!s.orientations.allows(m.orientation))
                return refuse(tr("Start from my shape: module %1 has an orientation the search does not allow (%2).")
                                  .arg(m.id)
                                  .arg(OrientationPalette::orientationName(m.orientation)));
        s.start = *organism;
    }
    const int failures = m_failures->currentIndex();
    s.failures = failures == 0 ? "none" : "single";
    s.worstFailure = failures != 2;
    s.failureWeight = m_weight->value();
    s.firstBudget = m_budgets.firstBudget;
    s.finalBudget = m_budgets.finalBudget;
    s.population = m_budgets.population;
    s.totalEvaluations = m_budgets.totalEvaluations;
    s.minutes = m_budgets.totalEvaluations > 0 ? 0 : m_minutes->value();
    s.seed = static_cast<std::uint64_t>(m_seed->value());
    const OptimizationRequest &request = m_document->settings().request;
    s.kind = request.kind;
    s.task = request.task;
    s.weights = request.weights;
    s.sim = request.sim;
    s.seconds = request.seconds;
    if (const auto checked = checkShapeSearchSettings(s); !checked)
        return refuse(QString::fromStdString(checked.error().file + ": " + checked.error().message));
    return true;
}

void SuggestShapesDialog::setModules(int modules)
{
    m_modules->setValue(modules);
}

void SuggestShapesDialog::setOrientations(const OrientationSet &allowed)
{
    for (std::size_t i = 0; i < m_orientationButtons.size(); ++i)
        m_orientationButtons[i]->setChecked(allowed.allows(OrientationPalette::orientations()[i]));
}

void SuggestShapesDialog::setStartFromShape(bool start)
{
    m_start->setChecked(start);
}

void SuggestShapesDialog::setFailureScore(FailureScore score, double weight)
{
    m_failures->setCurrentIndex(score == FailureScore::None ? 0 : score == FailureScore::Worst ? 1 : 2);
    m_weight->setValue(weight);
}

void SuggestShapesDialog::setMinutes(double minutes)
{
    m_minutes->setValue(minutes);
}

void SuggestShapesDialog::setSeed(int seed)
{
    m_seed->setValue(seed);
}

void SuggestShapesDialog::setEvaluationThreads(int threads)
{
    m_threads = threads;
}

void SuggestShapesDialog::setBudgets(const Budgets &budgets)
{
    m_budgets = budgets;
    updateButtons();
}

bool SuggestShapesDialog::isRunning() const
{
    return m_job && m_job->isRunning();
}

QString SuggestShapesDialog::statusText() const
{
    return m_status->text();
}

// The document's run is a cancelled one of these settings; its limits
// (minutes, evaluations) may differ, as a resumed search allows.
bool SuggestShapesDialog::canContinue() const
{
    const auto &run = m_document->shapeRun();
    if (!run || run->complete || run->state.isEmpty())
        return false;
    ShapeSearchSettings s;
    return settings(s) && shapeSearchSettingsToJson(s) == shapeSearchSettingsToJson(run->settings);
}

bool SuggestShapesDialog::start()
{
    if (isRunning())
        return false;
    ShapeSearchJob::Input input;
    QString error;
    if (!settings(input.settings, &error)) {
        showStatus([error] { return error; });
        return false;
    }
    input.threads = m_threads;
    const bool continuing = canContinue();
    if (continuing) {
        input.resumeFrom = m_document->shapeRun()->state;
        m_live = *m_document->shapeRun();
    } else {
        m_live = ShapeRun{};
        m_live.settings = input.settings;
    }
    m_gallery->showRun(m_live);
    m_job = std::make_unique<ShapeSearchJob>(std::move(input));
    ShapeSearchJob *job = m_job.get();
    connect(job, &ShapeSearchJob::shapeScored, this, &SuggestShapesDialog::showScored);
    connect(job, &ShapeSearchJob::evaluationsDone, this, &SuggestShapesDialog::showEvaluations);
    connect(job, &ShapeSearchJob::finished, this, [this, job] {
        keepRun(job->result(), true);
        jobEnded();
        Q_EMIT searchFinished();
    });
    connect(job, &ShapeSearchJob::cancelled, this, [this, job] {
        keepRun(job->result(), false);
        jobEnded();
        Q_EMIT searchStopped();
    });
    connect(job, &ShapeSearchJob::failed, this, [this](const QString &message) {
        showStatus([message] { return tr("The search could not run: %1").arg(message); });
        jobEnded();
        Q_EMIT searchStopped();
    });
    const ShapeSearchSettings &s = job->settings();
    if (s.totalEvaluations > 0)
        m_progress->setRange(0, static_cast<int>(std::min<long long>(s.totalEvaluations, std::numeric_limits<int>::max())));
    else
        m_progress->setRange(0, static_cast<int>(s.minutes * 60));
    m_progress->setValue(0);
    m_clock.start();
    showStatus([continuing] { return continuing ? tr("Continuing the search…") : tr("Searching…"); });
    if (!job->start())
        return false; // failed() has said why
    updateButtons();
    return true;
}

void SuggestShapesDialog::cancel()
{
    if (m_job)
        m_job->cancel();
}

void SuggestShapesDialog::showScored(const ShapeScored &scored)
{
    // A continued search that refused the kept state starts afresh: drop the old shapes.
    if (m_job && !m_job->resumed() && !m_live.state.isEmpty()) {
        m_live.shapes.clear();
        m_live.state = {};
    }
    m_live.update(scored.shape);
    m_gallery->showRun(m_live);
    showEvaluations(scored.evaluationsDone, scored.evaluationsTotal);
    const std::vector<const ShapeResult *> ranked = m_live.ranking();
    const int shapes = static_cast<int>(m_live.shapes.size());
    const long long evaluations = scored.evaluationsDone;
    const QString best = QString::fromStdString(ranked.front()->organism.name());
    const double dx = ranked.front()->healthyDx;
    showStatus([shapes, evaluations, best, dx] {
        return tr("%n shape(s) scored, %1 true evaluations; best so far %2, Δx %3 m", nullptr, shapes)
            .arg(QLocale().toString(evaluations), best, QLocale().toString(dx, 'f', 3));
    });
}

// The bar counts true evaluations under an evaluation limit, else seconds of the time budget.
void SuggestShapesDialog::showEvaluations(long long done, long long total)
{
    if (total > 0)
        m_progress->setValue(static_cast<int>(std::min<long long>(done, m_progress->maximum())));
    else
        m_progress->setValue(static_cast<int>(std::min<qint64>(m_clock.elapsed() / 1000, m_progress->maximum())));
}

void SuggestShapesDialog::keepRun(const ShapeRun &run, bool complete)
{
    m_live = run;
    m_gallery->showRun(m_live);
    const int shapes = static_cast<int>(run.shapes.size());
    if (complete) {
        m_progress->setValue(m_progress->maximum());
        m_document->undoStack()->push(new SetShapeRunCommand(m_document, run, [shapes] {
            return tr("Suggest shapes (%n shape(s))", nullptr, shapes);
        }));
        showStatus([shapes] { return tr("Done: %n shape(s) scored, stored in the project. Double-click one to open it.",
                                        nullptr, shapes); });
        return;
    }
    if (shapes > 0)
        m_document->undoStack()->push(new SetShapeRunCommand(m_document, run, [shapes] {
            return tr("Keep a cancelled shape search (%n shape(s))", nullptr, shapes);
        }));
    showStatus([shapes] {
        return shapes > 0 ? tr("Cancelled. %n scored shape(s) kept in the project; Continue goes on from them.", nullptr,
                               shapes)
                          : tr("Cancelled before the first shape was scored.");
    });
}

void SuggestShapesDialog::openShape(const QString &key)
{
    const ShapeResult *shape = m_live.find(key.toStdString());
    if (!shape)
        return;
    Q_EMIT openShapeRequested(shapeDocumentContent(m_live, *shape, m_document->settings()));
}

// The document's run in the gallery and its settings in the form, so that
// Continue is one click after a cancelled run.
void SuggestShapesDialog::showDocumentRun()
{
    const auto &run = m_document->shapeRun();
    if (!run) {
        m_live = {};
        m_gallery->clearRun();
        updateButtons();
        return;
    }
    m_live = *run;
    m_gallery->showRun(m_live);
    const ShapeSearchSettings &s = run->settings;
    m_modules->setValue(s.modules);
    setOrientations(s.orientations);
    m_start->setChecked(s.start.has_value());
    setFailureScore(s.failures == "none" ? FailureScore::None : s.worstFailure ? FailureScore::Worst : FailureScore::Mean,
                    s.failureWeight);
    if (s.minutes > 0)
        m_minutes->setValue(s.minutes);
    m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(s.seed, std::numeric_limits<int>::max())));
    m_budgets = {s.firstBudget, s.finalBudget, s.population, s.totalEvaluations};
    updateButtons();
}

void SuggestShapesDialog::jobEnded()
{
    m_job->wait(); // the worker has posted its last word; reap the thread now
    updateButtons();
}

void SuggestShapesDialog::abandon()
{
    if (!m_job)
        return;
    disconnect(m_job.get(), nullptr, this, nullptr);
    m_job.reset(); // cancels and joins
    m_progress->setValue(0);
    showStatus({});
    updateButtons();
}

void SuggestShapesDialog::closeEvent(QCloseEvent *event)
{
    // Closing is cancelling: what was scored is kept, as with Cancel.
    if (isRunning())
        cancel();
    QDialog::closeEvent(event);
}

void SuggestShapesDialog::updateButtons()
{
    const bool running = isRunning();
    for (QWidget *w : {static_cast<QWidget *>(m_modules), static_cast<QWidget *>(m_pitchOnly),
                       static_cast<QWidget *>(m_allOrientations), static_cast<QWidget *>(m_failures),
                       static_cast<QWidget *>(m_minutes), static_cast<QWidget *>(m_seed)})
        w->setEnabled(!running);
    for (QToolButton *b : m_orientationButtons)
        b->setEnabled(!running);
    m_weight->setEnabled(!running && m_failures->currentIndex() != 0);
    m_minutes->setEnabled(!running && m_budgets.totalEvaluations <= 0);
    m_start->setEnabled(!running && m_document->organism().has_value());
    if (!m_document->organism())
        m_start->setChecked(false);
    m_run->setText(running ? tr("Cancel") : canContinue() ? tr("Continue") : tr("Start"));
}

void SuggestShapesDialog::showStatus(std::function<QString()> describe)
{
    m_describeStatus = std::move(describe);
    m_status->setText(m_describeStatus ? m_describeStatus() : QString());
}

void SuggestShapesDialog::retranslate()
{
    setWindowTitle(tr("Suggest shapes"));
    m_modulesLabel->setText(tr("&Modules:"));
    m_modules->setToolTip(tr("How many modules every suggested shape has."));
    m_orientationsLabel->setText(tr("Orientations:"));
    for (std::size_t i = 0; i < m_orientationButtons.size(); ++i)
        m_orientationButtons[i]->setToolTip(tr("Allow %1").arg(OrientationPalette::orientationName(OrientationPalette::orientations()[i])));
    m_pitchOnly->setText(tr("Pitch only"));
    m_allOrientations->setText(tr("All"));
    m_start->setText(tr("Start from &my shape"));
    m_start->setToolTip(tr("The current robot is the search's first parent; its variations follow."));
    m_failuresLabel->setText(tr("&Failures in the score:"));
    m_failures->setItemText(0, tr("none (healthy robot only)"));
    m_failures->setItemText(1, tr("worst single stuck module"));
    m_failures->setItemText(2, tr("mean over single stuck modules"));
    m_weightLabel->setText(tr("&Weight:"));
    m_weight->setToolTip(tr("The score is (1 − weight) × healthy + weight × the failures' fitness."));
    m_minutesLabel->setText(tr("&Time budget:"));
    m_minutes->setSuffix(tr(" min"));
    m_minutes->setToolTip(tr("Wall-clock minutes; the search stops at the end of the shape under way."));
    m_seedLabel->setText(tr("S&eed:"));
    if (m_describeStatus)
        m_status->setText(m_describeStatus());
    updateButtons();
}

void SuggestShapesDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

} // namespace loco
