// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitlibraryjob.h"

#include "optim/evaluator.h"
#include "optim/threadpriority.h"

#include <QMetaObject>

#include <exception>

namespace loco {

GaitLibraryJob::GaitLibraryJob(Input input, QObject *parent) : QObject(parent), m_input(std::move(input))
{
    if (m_input.organism.moduleCount() > 0)
        m_scenarios = libraryScenarios(m_input.organism, m_input.settings);
    // A partial library of other settings would mix two builds: start afresh instead.
    if (m_input.resumeFrom
        && !checkResumable(*m_input.resumeFrom, m_input.organism, m_input.settings, std::string("library")))
        m_input.resumeFrom.reset();
    m_partial = m_input.resumeFrom;
}

GaitLibraryJob::~GaitLibraryJob()
{
    cancel();
    wait();
}

bool GaitLibraryJob::start()
{
    if (m_worker.busy())
        return false;
    QString problem;
    if (m_input.organism.moduleCount() < 1)
        problem = tr("The robot has no modules.");
    else if (m_scenarios.empty())
        problem = tr("No failure scenario to build a gait for.");
    else if (const auto checked = checkLibrarySettings(m_input.organism, m_input.settings); !checked)
        problem = QString::fromStdString(checked.error().file + ": " + checked.error().message);

    if (!problem.isEmpty()) {
        Q_EMIT failed(problem);
        return false;
    }
    return m_worker.start([this] { run(); });
}

void GaitLibraryJob::cancel()
{
    m_worker.cancel();
}

void GaitLibraryJob::wait()
{
    m_worker.wait();
}

void GaitLibraryJob::run()
{
    // Results reach the GUI thread as queued calls on this object, so the
    // public signals are emitted there and m_result is only touched there.
    auto post = [this](auto function) { QMetaObject::invokeMethod(this, std::move(function), Qt::QueuedConnection); };
    std::optional<GaitLibrary> library;
    try {
        lowerThisThreadPriority(); // the GUI and the live view come first
        Evaluator evaluator(m_input.threads, ThreadPriority::Background);
        library = buildGaitLibrary(m_input.organism, m_input.settings, evaluator,
                                   [&](const LibraryProgress &p) {
                                       // The pointer lives only during this call: copy what it shows.
                                       std::optional<GaitLibrary> finished;
                                       if (p.finished)
                                           finished = *p.finished;
                                       LibraryProgress sent = p;
                                       sent.finished = nullptr;
                                       post([this, sent, finished = std::move(finished)] {
                                           if (finished)
                                               m_partial = finished;
                                           Q_EMIT progress(sent);
                                       });
                                       return !m_worker.cancelRequested();
                                   },
                                   m_input.resumeFrom ? &*m_input.resumeFrom : nullptr);
    } catch (const std::exception &e) {
        post([this, message = QString::fromLocal8Bit(e.what())] {
            m_worker.done();
            Q_EMIT failed(message);
        });
        return;
    }
    if (!library) {
        post([this] {
            m_worker.done();
            Q_EMIT cancelled();
        });
        return;
    }
    post([this, library = std::move(*library)] {
        m_result = library;
        m_worker.done();
        Q_EMIT finished();
    });
}

} // namespace loco
