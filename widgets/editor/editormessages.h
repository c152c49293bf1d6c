// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;

namespace loco {

// The two message lines under the editor's grid: what the grid is (valid,
// its problems, the gait that no longer fits) and the last edit's note or
// the editor's key help. Both keep a fixed height whatever they say, so
// the grid above never moves when a message comes or goes (issue 8): the
// status is as tall as the key help needs at this width, the problems as
// tall as a few lines. What does not fit is cut short ("…"), and the whole
// text is in the tooltip.
class EditorMessages final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(EditorMessages)

public:
    explicit EditorMessages(QWidget *parent = nullptr);

    // `problem` draws the lines in red.
    void setProblems(const QStringList &lines, bool problem);
    QString problemsText() const { return m_problemLines.join(QLatin1Char('\n')); }

    // Empty shows the key help.
    void setStatus(const QString &message);
    QString status() const { return m_status; }

    QLabel *problemsLabel() const { return m_problemsLabel; }
    QLabel *statusLabel() const { return m_statusLabel; }

protected:
    void resizeEvent(QResizeEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    QString keyHelp() const;
    void updateHeights();
    void showProblems();
    void showStatus();

    QLabel *m_problemsLabel;
    QLabel *m_statusLabel;
    QStringList m_problemLines;
    bool m_problem = false;
    QString m_status;
};

} // namespace loco
