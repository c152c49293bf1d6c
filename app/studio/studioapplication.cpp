// SPDX-License-Identifier: GPL-3.0-or-later
#include "studioapplication.h"

#include <QElapsedTimer>

#include <algorithm>

namespace loco {

namespace {
constexpr std::size_t kKeptEvents = 5;
}

StudioApplication::StudioApplication(int &argc, char **argv)
    : QApplication(argc, argv)
{
}

void StudioApplication::startTimingEvents()
{
    m_timing = true;
    m_slowest.clear();
    QElapsedTimer clock;
    clock.start();
    m_startNs = clock.msecsSinceReference() * 1000000;
}

bool StudioApplication::notify(QObject *receiver, QEvent *event)
{
    if (!m_timing || m_depth > 0)
        return QApplication::notify(receiver, event);
    // Read before delivery: the receiver may be deleted by its event.
    const int type = event->type();
    const QString name = QString::fromLatin1(receiver->metaObject()->className()) + QLatin1Char(' ')
                         + receiver->objectName();
    QElapsedTimer clock;
    clock.start();
    ++m_depth;
    const bool handled = QApplication::notify(receiver, event);
    --m_depth;
    const double ms = double(clock.nsecsElapsed()) / 1e6;
    if (m_slowest.size() < kKeptEvents || ms > m_slowest.back().milliseconds) {
        const double at = double(clock.msecsSinceReference() * 1000000 - m_startNs) / 1e9;
        m_slowest.push_back({ms, at, name.trimmed(), type});
        std::sort(m_slowest.begin(), m_slowest.end(),
                  [](const SlowEvent &a, const SlowEvent &b) { return a.milliseconds > b.milliseconds; });
        if (m_slowest.size() > kKeptEvents)
            m_slowest.pop_back();
    }
    return handled;
}

} // namespace loco
