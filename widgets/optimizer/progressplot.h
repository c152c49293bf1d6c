// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/runobjective.h"
#include "optim/progressrecord.h"

#include <QColor>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <QPointer>

#include <map>
#include <memory>
#include <vector>

class QCPAxisRect;
class QCPGraph;
class QCustomPlot;
class QToolButton;

namespace loco {

class FitnessAxes;
class StudioDocument;

// Live plot of optimization runs, several overlaid: best (solid) and mean
// (dashed) fitness against true evaluations on top; true (solid) and
// estimated (dashed) evaluations per iteration below. Runs whose fitness
// measures different things (a healthy run's Eq. 4.1, a sum over 7 failure
// scenarios, other weights) get fitness axes of their own, each labelled
// with its objective and with its own legend (FitnessAxes). Appending is cheap;
// the plot redraws at most ten times a second. Each run's legend entry
// carries its settings in a tooltip. Repeats of one setting form a spread:
// their runs draw thin in its colour, and its median best fitness and
// quartile band (experiment/bestsofarspread.h) are drawn over them.
class ProgressPlot final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ProgressPlot)

public:
    explicit ProgressPlot(QWidget *parent = nullptr);
    ~ProgressPlot() override;

    // When `document` is replaced (a project opened, a robot, New), the
    // plot shows that document's runs and nothing else.
    void setDocument(StudioDocument *document);

    // A new, empty series drawn on `objective`'s axis; returns its id (ids
    // are never reused). With `spreadId` (from addSpread) it is one of that
    // spread's repeats, on the spread's axis.
    int addRun(const QString &name, const QString &settingsText, const RunObjective &objective, int spreadId = -1);
    // Appends one iteration of run `id`; unknown ids are ignored.
    void appendRecord(int id, const ProgressRecord &record);
    // A run with a whole history at once (a loaded file, a continued checkpoint).
    int addHistory(const QString &name, const QString &settingsText, const std::vector<ProgressRecord> &records,
                   const RunObjective &objective, int spreadId = -1);
    // Repeats of one setting: the median and quartile band of its runs.
    int addSpread(const QString &name, const QString &settingsText, const RunObjective &objective);
    void clear();

    int runCount() const { return static_cast<int>(m_runs.size()); }
    bool hasRun(int id) const { return m_runs.contains(id); }
    bool hasSpread(int id) const { return m_spreads.contains(id); }
    std::vector<int> runIds() const;
    QString runName(int id) const;
    QString runSettings(int id) const;
    QCPGraph *bestGraph(int id) const;
    QCPGraph *meanGraph(int id) const;
    QCPGraph *trueCountGraph(int id) const;
    QCPGraph *estimatedCountGraph(int id) const;
    // A spread's median, lower and upper quartile (the band fills between).
    QCPGraph *spreadMedianGraph(int id) const;
    QCPGraph *spreadLowerGraph(int id) const;
    QCPGraph *spreadUpperGraph(int id) const;
    QCustomPlot *customPlot() const { return m_plot; }
    const FitnessAxes &fitnessAxes() const { return *m_axes; }

    // A history CSV (`loco optimize --history`) or a checkpoint file as a
    // new run named after the file; -1 with a message on error. A checkpoint
    // says what its run measured; a CSV does not (its own axis says so).
    int openHistoryFile(const QString &path, QString *error = nullptr);
    // PNG, SVG or PDF by suffix (see exportPlot).
    bool exportTo(const QString &path, int width = 0, int height = 0);

public Q_SLOTS:
    void replotNow();      // fits the axes (unless the user zoomed) and draws
    void openHistoryDialog();
    void exportDialog();

Q_SIGNALS:
    void errorOccurred(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    struct Run
    {
        QString name;
        QString settings;
        QColor color;
        QCPGraph *best = nullptr;
        QCPGraph *mean = nullptr;
        QCPGraph *trueCount = nullptr;
        QCPGraph *estimatedCount = nullptr;
        ProgressRecord last;
        bool hasLast = false;
    };
    struct Spread
    {
        QString name;
        QString settings;
        QColor color;
        std::vector<int> members; // run ids
        QCPAxisRect *rect = nullptr; // its objective's fitness axis
        QCPGraph *median = nullptr;
        QCPGraph *lower = nullptr;
        QCPGraph *upper = nullptr;
    };

    void retranslate();
    void arrangeRects(); // side by side or stacked, by the plot's shape
    const Run *runOf(const QCPGraph *graph) const;
    void scheduleReplot();
    void fitAxes();
    void updateSpreads();
    bool showSpreadTip(const QPoint &pos, const QPoint &globalPos);

    QCustomPlot *m_plot = nullptr;
    std::unique_ptr<FitnessAxes> m_axes;
    QCPAxisRect *m_countRect = nullptr;
    QPointer<StudioDocument> m_document; // its robot counts a checkpoint's all:K scenarios
    QToolButton *m_openButton = nullptr;
    QToolButton *m_exportButton = nullptr;
    QToolButton *m_clearButton = nullptr;
    QTimer m_replotTimer;
    std::map<int, Run> m_runs;
    std::map<int, Spread> m_spreads;
    int m_nextId = 1;
    bool m_autoFit = true;   // off once the user drags or zooms; a double click restores it
};

} // namespace loco
