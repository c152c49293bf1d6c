// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QApplication>
#include <QString>

#include <vector>

namespace loco {

// The studio's QApplication. When asked (the performance probe), it times
// every event delivery on the GUI thread and keeps the slowest, so a latency
// figure comes with the receiver and event that caused it.
class StudioApplication final : public QApplication
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StudioApplication)

public:
    struct SlowEvent
    {
        double milliseconds = 0;
        double atSeconds = 0; // since timing started
        QString receiver;     // class and object name
        int eventType = 0;    // QEvent::Type
    };

    StudioApplication(int &argc, char **argv);

    void startTimingEvents();
    // The slowest deliveries since startTimingEvents(), slowest first.
    std::vector<SlowEvent> slowestEvents() const { return m_slowest; }

    bool notify(QObject *receiver, QEvent *event) override;

private:
    bool m_timing = false;
    int m_depth = 0; // nested deliveries count once, in the outermost
    qint64 m_startNs = 0;
    std::vector<SlowEvent> m_slowest;
};

} // namespace loco
