// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapesearchjob.h"

#include "optim/evaluator.h"
#include "optim/threadpriority.h"

#include <QMetaObject>

#include <exception>

namespace loco {

namespace {

// The run as the document keeps it: the checkpoints are the state's.
ShapeRun runOf(const ShapeSearch &search, bool complete)
{
    ShapeRun run;
    run.settings = search.settings();
    run.shapes = search.shapes();
    for (ShapeResult &shape : run.shapes)
        shape.checkpoint = {};
    run.state = search.state();
    run.complete = complete;
    return run;
}

} // namespace

ShapeSearchJob::ShapeSearchJob(Input input, QObject *parent) : QObject(parent), m_input(std::move(input))
{
}

ShapeSearchJob::~ShapeSearchJob()
{
    cancel();
    wait();
}

bool ShapeSearchJob::start()
{
    if (m_worker.busy())
        return false;
    if (const auto checked = checkShapeSearchSettings(m_input.settings); !checked) {
        Q_EMIT failed(QString::fromStdString(checked.error().file + ": " + checked.error().message));
        return false;
    }
    return m_worker.start([this] { run(); });
}

void ShapeSearchJob::cancel()
{
    m_worker.cancel();
}

void ShapeSearchJob::wait()
{
    m_worker.wait();
}

void ShapeSearchJob::run()
{
    // Results reach the GUI thread as queued calls on this object, so the
    // public signals are emitted there and m_result is only touched there.
    auto post = [this](auto function) { QMetaObject::invokeMethod(this, std::move(function), Qt::QueuedConnection); };
    ShapeRun run;
    bool complete = false;
    try {
        lowerThisThreadPriority(); // the GUI and the live view come first
        Evaluator evaluator(m_input.threads, ThreadPriority::Background);
        ShapeSearch search(m_input.settings, evaluator);
        // A state of other settings is refused and the search starts afresh.
        const bool resumed = !m_input.resumeFrom.isEmpty() && search.restore(m_input.resumeFrom).ok();
        post([this, resumed] { m_resumed = resumed; });
        complete = search.run([&](const ShapeSearchEvent &event) {
            if (event.shape) {
                ShapeScored scored{*event.shape, event.promoted, event.evaluationsDone, event.evaluationsTotal,
                                   event.shapesScored};
                scored.shape.checkpoint = {};
                post([this, scored = std::move(scored)] { Q_EMIT shapeScored(scored); });
            } else {
                post([this, done = event.evaluationsDone, total = event.evaluationsTotal] {
                    Q_EMIT evaluationsDone(done, total);
                });
            }
            return !m_worker.cancelRequested();
        });
        run = runOf(search, complete);
    } catch (const std::exception &e) {
        post([this, message = QString::fromLocal8Bit(e.what())] {
            m_worker.done();
            Q_EMIT failed(message);
        });
        return;
    }
    post([this, complete, run = std::move(run)] {
        m_result = run;
        m_worker.done();
        if (complete)
            Q_EMIT finished();
        else
            Q_EMIT cancelled();
    });
}

} // namespace loco
