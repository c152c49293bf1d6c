// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/shaperun.h"
#include "document/studiodocument.h"

#include <QDialog>
#include <QElapsedTimer>

#include <array>
#include <functional>
#include <memory>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace loco {

class ShapeGallery;
class ShapeSearchJob;
struct ShapeScored;

// Organism dock ▸ Suggest shapes…: a shape search's settings (module
// count, allowed orientations, the current robot as the first parent,
// failures in the score, a time budget, a seed; physics, task and CPG are
// the document's), the search in the background with a gallery that fills
// as shapes are scored, best first, and the run stored in the document as
// an undo step. A cancelled run is kept too, and the next run with the same
// settings continues it. Double-clicking a shape asks for it, with its
// gait, in a new document (openShapeRequested). Closing the dialog or the
// studio cancels the search and waits for it (docs/shapes-studio.md).
class SuggestShapesDialog final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SuggestShapesDialog)

public:
    explicit SuggestShapesDialog(StudioDocument *document, QWidget *parent = nullptr);
    ~SuggestShapesDialog() override;

    // The settings as the form says them (physics etc. from the document);
    // false with `error` set when they cannot make a search.
    bool settings(ShapeSearchSettings &settings, QString *error = nullptr) const;

    enum class FailureScore { None, Worst, Mean };
    void setModules(int modules);
    void setOrientations(const OrientationSet &allowed);
    OrientationSet orientations() const;
    void setStartFromShape(bool start);
    void setFailureScore(FailureScore score, double weight = 0.5);
    void setMinutes(double minutes);
    void setSeed(int seed);
    void setEvaluationThreads(int threads); // 0: all cores
    // What the form does not show: the budgets of successive halving
    // (first, final), the shapes per generation and a limit in true
    // evaluations. Scripted runs and tests use it where minutes are too
    // coarse; with totalEvaluations > 0 it replaces the time budget.
    struct Budgets
    {
        long long firstBudget = ShapeSearchSettings{}.firstBudget;
        long long finalBudget = ShapeSearchSettings{}.finalBudget;
        int population = ShapeSearchSettings{}.population;
        long long totalEvaluations = 0;
    };
    void setBudgets(const Budgets &budgets);

    bool isRunning() const;
    ShapeGallery *gallery() const { return m_gallery; }
    QPushButton *runButton() const { return m_run; }
    QString statusText() const;

public Q_SLOTS:
    // Starts (or continues) the search; false if it cannot start (the status says why).
    bool start();
    void cancel();

Q_SIGNALS:
    void searchFinished(); // the document holds the new run
    void searchStopped();  // cancelled (what was scored kept) or failed
    // A gallery shape, with its gait, as a new document's content.
    void openShapeRequested(const loco::StudioDocument::Content &content);

protected:
    void changeEvent(QEvent *event) override;
    void closeEvent(QCloseEvent *event) override;

private:
    void showScored(const ShapeScored &scored);
    void showEvaluations(long long done, long long total);
    void keepRun(const ShapeRun &run, bool complete);
    void openShape(const QString &key);
    void showDocumentRun();
    bool canContinue() const;
    void jobEnded();
    void abandon();
    void updateButtons();
    void showStatus(std::function<QString()> describe);
    void retranslate();

    StudioDocument *m_document;
    QLabel *m_modulesLabel = nullptr;
    QSpinBox *m_modules = nullptr;
    QLabel *m_orientationsLabel = nullptr;
    std::array<QToolButton *, 8> m_orientationButtons{};
    QToolButton *m_pitchOnly = nullptr;
    QToolButton *m_allOrientations = nullptr;
    QCheckBox *m_start = nullptr;
    QLabel *m_failuresLabel = nullptr;
    QComboBox *m_failures = nullptr;
    QLabel *m_weightLabel = nullptr;
    QDoubleSpinBox *m_weight = nullptr;
    QLabel *m_minutesLabel = nullptr;
    QDoubleSpinBox *m_minutes = nullptr;
    QLabel *m_seedLabel = nullptr;
    QSpinBox *m_seed = nullptr;
    ShapeGallery *m_gallery = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    std::function<QString()> m_describeStatus;
    QPushButton *m_run = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    int m_threads = 0;
    Budgets m_budgets;
    ShapeRun m_live; // the run under way, as far as the gallery has been told
    QElapsedTimer m_clock;
    std::unique_ptr<ShapeSearchJob> m_job;
};

} // namespace loco
