// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitmeasurer.h"

#include "document/studiodocument.h"
#include "gaitmeasurejob.h"

#include <QMetaObject>

namespace loco {

GaitMeasurer::GaitMeasurer(StudioDocument *document, QObject *parent) : QObject(parent), m_document(document)
{
    connect(m_document, &StudioDocument::gaitsChanged, this, &GaitMeasurer::schedule);
    // The wave follows the physics and weights.
    connect(m_document, &StudioDocument::settingsChanged, this, &GaitMeasurer::schedule);
    // Another robot: what runs was for gaits that may not fit any more.
    connect(m_document, &StudioDocument::organismChanged, this, [this] {
        stopJob();
        schedule();
    });
    connect(m_document, &StudioDocument::documentReplaced, this, [this] {
        stopJob();
        m_failed.clear();
        schedule();
    });
    schedule();
}

// The job's destructor cancels and joins.
GaitMeasurer::~GaitMeasurer() = default;

bool GaitMeasurer::isBusy() const
{
    return m_job && m_job->isRunning();
}

// Many changes in a row (a project opening) start one job, once control
// returns to the event loop.
void GaitMeasurer::schedule()
{
    if (m_scheduled)
        return;
    m_scheduled = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
            m_scheduled = false;
            startNeeded();
        },
        Qt::QueuedConnection);
}

void GaitMeasurer::startNeeded()
{
    if (isBusy())
        return; // jobEnded() looks again
    const std::optional<Organism> &organism = m_document->organism();
    const OptimizationRequest &request = m_document->settings().request;
    std::vector<GaitMeasureJob::Task> tasks;
    std::set<QByteArray> seen;
    auto consider = [&](const Gait &gait) {
        if (!organism || !gaitFitsOrganism(gait, *organism))
            return; // only its own robot can play it; its results stay as they are
        const QByteArray key = gaitKey(gait);
        if (!seen.insert(key).second || m_failed.contains(key))
            return;
        const GaitResults *known = m_document->results(key);
        const bool current = known && known->tool == resultsTool();
        GaitMeasureJob::Task task{key, gait, !(current && known->healthy), {}, {}};
        // A trained gait is judged on what it was trained for; the failure
        // map's scenarios give way to them.
        if (gait.training
            && !(current && known->scenarios && known->scenarios->source == ScenarioFitness::Source::Training
                 && known->scenarios->scenarios == gait.training->scenarios))
            task.scenarios = gait.training->scenarios;
        // With ranges set, each gait's spread over the physics the next run
        // would draw (its seed), around the gait's own physics.
        if (request.simRanges) {
            std::vector<SimConfig> physics = request.simRanges->draw(gait.config, request.seed);
            if (!(current && known->spread && known->spread->physics == physics))
                task.physics = std::move(physics);
        }
        if (task.healthy || !task.scenarios.empty() || !task.physics.empty())
            tasks.push_back(std::move(task));
    };
    if (const auto wave = m_document->builtInWave())
        consider(wave->gait);
    for (const NamedGait &named : m_document->gaits())
        consider(named.gait);
    if (tasks.empty()) {
        Q_EMIT idle();
        return;
    }

    m_pending.clear();
    for (const GaitMeasureJob::Task &task : tasks)
        m_pending[task.key] = (task.healthy ? 1 : 0) + (task.scenarios.empty() ? 0 : 1) + (task.physics.empty() ? 0 : 1);
    m_job = std::make_unique<GaitMeasureJob>(*organism, std::move(tasks), m_threads);
    auto reported = [this](const QByteArray &key) {
        const auto it = m_pending.find(key);
        if (it != m_pending.end() && --it->second <= 0)
            m_pending.erase(it);
    };
    connect(m_job.get(), &GaitMeasureJob::healthyMeasured, this,
            [this, reported](const QByteArray &key, const HealthyRun &run) {
                reported(key);
                m_document->setHealthyRun(key, run);
            });
    connect(m_job.get(), &GaitMeasureJob::scenariosMeasured, this,
            [this, reported](const QByteArray &key, const std::vector<FailureScenario> &scenarios,
                             const std::vector<double> &fitness) {
                reported(key);
                m_document->setScenarioFitness(key, {ScenarioFitness::Source::Training, scenarios, fitness});
            });
    connect(m_job.get(), &GaitMeasureJob::spreadMeasured, this,
            [this, reported](const QByteArray &key, const RangeSpreadResult &spread) {
                reported(key);
                m_document->setRangeSpread(key, spread);
            });
    connect(m_job.get(), &GaitMeasureJob::failed, this, [this](const QByteArray &key, const QString &message) {
        m_pending.erase(key);
        m_failed.insert(key);
        Q_EMIT failed(message);
    });
    connect(m_job.get(), &GaitMeasureJob::finished, this, &GaitMeasurer::jobEnded);
    connect(m_job.get(), &GaitMeasureJob::cancelled, this, &GaitMeasurer::jobEnded);
    m_job->start();
    Q_EMIT busyChanged(true);
}

void GaitMeasurer::jobEnded()
{
    // Its last word is posted and its evaluator's threads are joined; its
    // own low-priority thread may not have returned yet, so it is joined
    // when the next job ends (or with us), not now on the GUI thread.
    m_finished = std::move(m_job);
    m_pending.clear();
    Q_EMIT busyChanged(false);
    // What changed meanwhile; not from inside the job's signal, since
    // starting replaces (destroys) the job.
    schedule();
}

void GaitMeasurer::stopJob()
{
    if (!m_job)
        return;
    // Its results would still be right (they are keyed by the gait), but
    // they are for gaits that may be gone: let it end without blocking the
    // GUI; as our child it is still cancelled and joined if we go first.
    GaitMeasureJob *job = m_job.release();
    const bool wasBusy = job->isRunning();
    disconnect(job, nullptr, this, nullptr);
    job->setParent(this);
    job->cancel();
    if (!job->isRunning()) {
        job->deleteLater();
    } else {
        connect(job, &GaitMeasureJob::finished, job, &QObject::deleteLater);
        connect(job, &GaitMeasureJob::cancelled, job, &QObject::deleteLater);
    }
    m_pending.clear();
    if (wasBusy)
        Q_EMIT busyChanged(false);
}

} // namespace loco
