// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/shaperun.h"
#include "jobs/jobthread.h"

#include <QJsonObject>
#include <QObject>
#include <QString>

namespace loco {

// What the gallery is told each time the search scores a shape: a copy
// (its checkpoint left out), since the search's own lives on in the worker.
struct ShapeScored
{
    ShapeResult shape;
    bool promoted = false;
    long long evaluationsDone = 0;
    long long evaluationsTotal = 0; // 0: only a time limit
    int shapesScored = 0;
};

// Runs a ShapeSearch in a background thread the job owns, on a pool of
// evaluation threads. Cancellable (the search's progress callback says
// stop); continues a cancelled run from its state when given one; the
// destructor cancels and joins, so no thread outlives the job. Signals
// arrive on the job's (GUI) thread.
class ShapeSearchJob final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ShapeSearchJob)

public:
    struct Input
    {
        ShapeSearchSettings settings;
        QJsonObject resumeFrom; // ShapeSearch::state() of a run of these settings; empty: afresh
        int threads = 0;        // evaluation threads, <= 0: all cores
    };

    explicit ShapeSearchJob(Input input, QObject *parent = nullptr);
    ~ShapeSearchJob() override;

    const ShapeSearchSettings &settings() const { return m_input.settings; }
    // Starts the work once; false if already started or the settings are
    // refused (then failed() has been emitted with the reason).
    bool start();
    // Asks the search to stop at its next progress report; returns at once.
    void cancel();
    // Blocks until the worker thread has ended (for tests and destructors).
    void wait();
    bool isRunning() const { return m_worker.isRunning(); }
    // True when the run went on from resumeFrom (valid once the work began).
    bool resumed() const { return m_resumed; }

    // The run as the search left it (shapes, state, complete): valid after
    // finished() or cancelled().
    const ShapeRun &result() const { return m_result; }

Q_SIGNALS:
    void shapeScored(const loco::ShapeScored &scored);
    // Between shapes: each iteration of a shape's gait search.
    void evaluationsDone(long long done, long long total);
    void finished();  // result() is complete
    void cancelled(); // result() holds what was scored
    void failed(const QString &message);

private:
    void run();

    Input m_input;
    ShapeRun m_result;
    bool m_resumed = false;
    JobThread m_worker; // last: joined before the members its work uses are destroyed
};

} // namespace loco
