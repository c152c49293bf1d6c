// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "fitness/evaluation.h"
#include "gait/gait.h"
#include "jobs/jobthread.h"
#include "organism/organism.h"

#include <QObject>

namespace loco {

// What the studio's simulator predicts for a trial: the gait on the
// organism, with the gait's physics, for the trial's seconds, in a thread
// the job owns (a big robot's seconds must not freeze the dock). The
// destructor joins. finished() arrives on the GUI thread.
class TrialPrediction final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TrialPrediction)

public:
    TrialPrediction(Organism organism, Gait gait, double seconds, QObject *parent = nullptr);
    ~TrialPrediction() override;

    bool start();
    bool isDone() const { return m_done; }
    const Evaluation &result() const { return m_result; } // once done

Q_SIGNALS:
    void finished();

private:
    Organism m_organism;
    Gait m_gait;
    double m_seconds;
    Evaluation m_result;
    bool m_done = false;
    JobThread m_worker; // last: joined before the members its work uses go
};

} // namespace loco
