// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QObject>

#include <map>
#include <memory>
#include <set>

namespace loco {

class GaitMeasureJob;
class StudioDocument;

// Keeps the document's simulated gait results complete: whenever the gaits,
// the robot or the physics change, every gait that fits the robot, and the
// built-in wave, that lacks its healthy run (or, for a gait trained under
// failures, its fitness under the training scenarios) is simulated by a
// GaitMeasureJob in the background and the results are written into the
// document as they arrive. Another document or robot stops the job.
class GaitMeasurer final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitMeasurer)

public:
    explicit GaitMeasurer(StudioDocument *document, QObject *parent = nullptr);
    ~GaitMeasurer() override;

    // Evaluation threads, <= 0: one per core (the results do not depend on it).
    void setThreads(int threads) { m_threads = threads; }
    bool isBusy() const;
    // The gait is being simulated (or waits its turn in the running job).
    bool isPending(const QByteArray &key) const { return m_pending.contains(key); }

Q_SIGNALS:
    void busyChanged(bool busy);
    // Nothing is left to simulate: every result the table can have is there.
    void idle();
    void failed(const QString &message);

private:
    void schedule();
    void startNeeded();
    void stopJob();
    void jobEnded();

    StudioDocument *m_document;
    int m_threads = 0;
    bool m_scheduled = false;
    std::unique_ptr<GaitMeasureJob> m_job;
    std::map<QByteArray, int> m_pending;  // key → parts of it not reported yet
    std::set<QByteArray> m_failed;        // not tried again in this document
};

} // namespace loco
