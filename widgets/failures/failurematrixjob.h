// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurematrix.h"
#include "gait/gait.h"
#include "organism/organism.h"
#include "jobs/jobthread.h"

#include <QObject>


namespace loco {

// Scores gaits under every combination of at most K modules stuck at 0 in a
// background thread the job owns, on a pool of evaluation threads
// (LocomotionProblem::evaluateEach). Cancellable; the destructor cancels and
// joins, so no thread outlives the job. Signals arrive on the job's thread.
class FailureMatrixJob final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(FailureMatrixJob)

public:
    struct Input
    {
        Organism organism;
        std::vector<QString> gaitNames;
        std::vector<Gait> gaits;     // each must fit the organism
        int maxFailed = 1;
        double seconds = 0;          // <= 0: each gait's own duration
        int threads = 0;             // evaluation threads, <= 0: all cores
    };

    explicit FailureMatrixJob(Input input, QObject *parent = nullptr);
    ~FailureMatrixJob() override;

    // Starts the work once; false if already started or the input is unusable
    // (then failed() has been emitted with the reason).
    bool start();
    // Asks the work to stop after the evaluations in flight; returns at once.
    void cancel();
    // Blocks until the worker thread has ended (for tests and destructors).
    void wait();
    // From start() until finished(), cancelled() or failed() is delivered.
    bool isRunning() const { return m_worker.isRunning(); }

    const FailureMatrix &result() const { return m_result; } // valid after finished()

Q_SIGNALS:
    void progress(int done, int total);   // evaluations
    void finished();                      // result() is complete
    void cancelled();
    void failed(const QString &message);

private:
    void run(FailureMatrix matrix);

    Input m_input;
    FailureMatrix m_result;
    JobThread m_worker; // last: joined before the members its work uses are destroyed
};

} // namespace loco
