// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gaitlibrary.h"
#include "jobs/jobthread.h"
#include "optim/gaitlibrarybuilder.h"
#include "organism/organism.h"

#include <QObject>
#include <QString>

#include <optional>

namespace loco {

// Builds a gait library (buildGaitLibrary) in a background thread the job
// owns, on a pool of evaluation threads. Cancellable; resumes from a
// partial library when given one; the destructor cancels and joins, so no
// thread outlives the job. Signals arrive on the job's (GUI) thread.
class GaitLibraryJob final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitLibraryJob)

public:
    struct Input
    {
        Organism organism;
        LibrarySettings settings;
        std::optional<GaitLibrary> resumeFrom; // its finished entries are kept
        int threads = 0;                       // evaluation threads, <= 0: all cores
    };

    explicit GaitLibraryJob(Input input, QObject *parent = nullptr);
    ~GaitLibraryJob() override;

    // A resumeFrom of another robot or other settings is dropped here.
    // The scenarios the build goes through, in its order.
    const std::vector<FailureScenario> &scenarios() const { return m_scenarios; }

    // Starts the work once; false if already started or the input is
    // unusable (then failed() has been emitted with the reason).
    bool start();
    // Asks the work to stop at the next progress report; returns at once.
    void cancel();
    // Blocks until the worker thread has ended (for tests and destructors).
    void wait();
    bool isRunning() const { return m_worker.isRunning(); }

    const GaitLibrary &result() const { return m_result; } // valid after finished()
    // The library as far as it got (its finished entries, maybe the robust
    // gait): what a resumed build starts from. Nullopt before the first
    // scenario is done.
    const std::optional<GaitLibrary> &partial() const { return m_partial; }

Q_SIGNALS:
    void progress(const loco::LibraryProgress &progress);
    void finished(); // result() is the whole library
    void cancelled(); // partial() holds what was finished
    void failed(const QString &message);

private:
    void run();

    Input m_input;
    std::vector<FailureScenario> m_scenarios;
    GaitLibrary m_result;
    std::optional<GaitLibrary> m_partial;
    JobThread m_worker; // last: joined before the members its work uses are destroyed
};

} // namespace loco
