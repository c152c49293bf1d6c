// SPDX-License-Identifier: GPL-3.0-or-later
#include "studyreport.h"

#include "comparisonfigure.h"
#include "failurefigure.h"
#include "reportfigure.h"
#include "reporthtml.h"
#include "sweepfigure.h"
#include "experiment/analysiscsv.h"
#include "experiment/analysisresults.h"
#include "atomicfile.h"

#include <QDir>
#include <QJsonDocument>

#include <algorithm>
#include <functional>
#include <map>

namespace loco {

namespace {

// The report is in English only (no tr()): "1 run", "2 runs".
QString counted(long long n, const char *one, const char *many)
{
    return QString::number(n) + QLatin1Char(' ') + QLatin1String(n == 1 ? one : many);
}

QString q(const std::string &text)
{
    return QString::fromStdString(text);
}

QString figureName(const std::string &prefix, const std::string &name)
{
    return q(analysis::slug(prefix + "-" + name));
}

bool addFigure(const QString &dir, ReportHtml &html, StudyReportSummary &summary, ReportFigure figure,
               const std::function<void(QCustomPlot *)> &draw, Error &error)
{
    QString message;
    if (!renderReportFigure(dir, figure, draw, &message)) {
        error = Error{message.toStdString(), 0, 0, "cannot write the figure"};
        const int colon = message.lastIndexOf(QStringLiteral(": "));
        if (colon > 0)
            error = Error{message.left(colon).toStdString(), 0, 0, message.mid(colon + 2).toStdString()};
        return false;
    }
    html.figure(figure);
    summary.figures.append(figure.name);
    return true;
}

bool sweepSection(const QString &dir, const AnalysisStudy &study, const AnalysisSweep &sweep, ReportHtml &html,
                  StudyReportSummary &summary, Error &error)
{
    html.heading(QStringLiteral("Parameter sweep (thesis 4.3.1, Figs. 4.5–4.7, Table 4.1)"));
    QString baseline;
    for (const auto &[key, value] : study.baseline)
        baseline += (baseline.isEmpty() ? "" : ", ") + q(key) + QLatin1Char('=') + q(value.text);
    html.paragraph(QStringLiteral(
        "For every robot, CPG and method and every value of the swept settings: the mean and sample standard deviation "
        "(divisor n − 1) of the runs' best fitness, and the mean wall-clock seconds per run. The p-value is that of a "
        "two-sided Welch unequal-variance t-test of the runs' best fitness against the baseline %1 at the same other "
        "settings: t = (m − m₀)/√(s²/n + s₀²/n₀), Welch–Satterthwaite degrees of freedom, Student's t distribution from "
        "Boost.Math. The thesis says only “t-test”; Welch's form does not assume equal variances. Relative time is the "
        "mean wall-clock time divided by the baseline's; relative evaluations likewise for true fitness evaluations.")
                       .arg(baseline.isEmpty() ? QStringLiteral("(none given: no t-tests)") : baseline));
    html.paragraph(QStringLiteral(
        "Chosen setting (Table 4.1): the thesis picks the setting that “must lower the computation time and must be "
        "evaluated by sufficiently high p-value”; its choices had p between about 45 % and 70 %. Rule used here: among "
        "the non-baseline settings with p ≥ %1 and relative time < 1, the one with the lowest relative time (ties: the "
        "higher p); if none qualifies, the baseline is kept.")
                       .arg(sweep.pMin));

    if (!sweep.choices.empty()) {
        // Pivot like Table 4.1: robots down, method / CPG across.
        std::vector<std::string> robots, columns;
        std::map<std::pair<std::string, std::string>, const SweepChoice *> cells;
        for (const SweepChoice &c : sweep.choices) {
            const std::string column = c.method + " / " + c.cpg + (c.context.empty() ? "" : " " + c.context);
            if (std::find(robots.begin(), robots.end(), c.robot) == robots.end())
                robots.push_back(c.robot);
            if (std::find(columns.begin(), columns.end(), column) == columns.end())
                columns.push_back(column);
            cells[{c.robot, column}] = &c;
        }
        QStringList header{QStringLiteral("robot")};
        for (const std::string &c : columns)
            header << q(c);
        std::vector<QStringList> rows;
        for (const std::string &robot : robots) {
            QStringList row{q(robot)};
            for (const std::string &column : columns) {
                const auto it = cells.find({robot, column});
                if (it == cells.end()) {
                    row << QString();
                    continue;
                }
                const SweepChoice &c = *it->second;
                row << q(c.setting) + QStringLiteral(" (p = %1, time %2%3)")
                                          .arg(ReportHtml::number(c.pValue, 2), ReportHtml::number(c.relativeTime, 2),
                                               c.fellBack ? QStringLiteral(", no setting qualified") : QString());
            }
            rows.push_back(row);
        }
        html.table(QStringLiteral("Chosen settings (as Table 4.1)"), header, rows);
    }

    QStringList header{QStringLiteral("series")};
    for (const std::string &key : sweep.keys)
        header << q(key);
    header << QStringLiteral("n") << QStringLiteral("mean best") << QStringLiteral("sd") << QStringLiteral("rel. time")
           << QStringLiteral("rel. evaluations") << QStringLiteral("Welch t") << QStringLiteral("df")
           << QStringLiteral("p-value");
    std::vector<QStringList> rows;
    for (const SweepRow &r : sweep.rows) {
        QStringList row{q(r.series) + (r.baseline ? QStringLiteral(" (baseline)") : QString())};
        for (const auto &[key, value] : r.coordinates)
            row << q(value.text);
        row << QString::number(r.n) << ReportHtml::number(r.meanBest) << ReportHtml::number(r.sdBest)
            << ReportHtml::number(r.relativeTime, 3) << ReportHtml::number(r.relativeEvaluations, 3)
            << ReportHtml::number(r.t) << ReportHtml::number(r.df) << ReportHtml::number(r.pValue, 3);
        rows.push_back(row);
    }
    html.table(QStringLiteral("Every setting (tables/sweep.csv)"), header, rows);

    std::vector<std::string> series;
    for (const SweepRow &r : sweep.rows) {
        if (std::find(series.begin(), series.end(), r.series) == series.end())
            series.push_back(r.series);
    }
    for (const std::string &s : series) {
        ReportFigure figure{figureName("sweep", s), q(s) + QStringLiteral(": mean best fitness (± sd), Welch p-value "
                                                                           "against the baseline and relative time"),
                            {}};
        if (!addFigure(dir, html, summary, figure, [&](QCustomPlot *plot) { drawSweepFigure(plot, sweep, s); }, error))
            return false;
    }
    return true;
}

bool comparisonSection(const QString &dir, const AnalysisStudy &study, const AnalysisComparison &comparison,
                       ReportHtml &html, StudyReportSummary &summary, Error &error)
{
    html.heading(QStringLiteral("Method comparison (thesis 4.3.2, Figs. 4.8–4.10)"));
    html.paragraph(QStringLiteral(
        "For each robot and CPG, the interval from 0 to the highest true-evaluation count reached by any run of the "
        "compared methods is divided into %1 equal parts. At every dividing point E each run contributes its best "
        "fitness so far: the best value of the last history row with true_evaluations ≤ E (a run with no row yet is "
        "left out; n counts the runs in a box). Boxes show the quartiles by linear interpolation between order "
        "statistics (Hyndman–Fan type 7, as R and NumPy), whiskers reach the most extreme run within 1.5 IQR of the "
        "box, the rest are drawn as outliers. A light box means every run of that method had finished before E: it "
        "shows the method's final results, as the thesis's light blue boxes.")
                       .arg(study.options.bins));
    html.paragraph(QStringLiteral(
        "Median curves: the median over the runs of the best fitness so far at %1 evenly spaced evaluation counts (a "
        "run with no result yet counts as −∞, so the curve starts once half the runs have one). Evaluations to reach a "
        "target: the smallest true-evaluation count at which the method's median reaches the target; the targets are "
        "the spec's \"targets\", then each method's final median (how long one method takes to match another's "
        "result).")
                       .arg(study.options.curvePoints));
    for (const ComparisonGroup &g : comparison.groups) {
        html.subheading(q(g.name));
        QStringList runs;
        for (std::size_t m = 0; m < g.methods.size(); ++m)
            runs << q(g.methods[m]) + QStringLiteral(": ") + counted(g.runCounts[m], "run", "runs");
        html.paragraph(runs.join(QStringLiteral(", ")) + QStringLiteral("; most true evaluations %1.").arg(g.maxEvaluations));
        ReportFigure boxes{figureName("comparison", g.name + "-boxes"),
                           q(g.name) + QStringLiteral(": best fitness so far binned by true evaluations"), {}};
        if (!addFigure(dir, html, summary, boxes, [&](QCustomPlot *plot) { drawComparisonBoxes(plot, g); }, error))
            return false;
        ReportFigure medians{figureName("comparison", g.name + "-median"), q(g.name) + QStringLiteral(": median curves"), {}};
        if (!addFigure(dir, html, summary, medians, [&](QCustomPlot *plot) { drawComparisonMedians(plot, g); }, error))
            return false;
        std::vector<QStringList> rows;
        for (const ComparisonTarget &t : g.targets)
            rows.push_back({q(t.method), ReportHtml::number(t.target), q(t.source),
                            t.evaluations ? QString::number(*t.evaluations) : QStringLiteral("not reached")});
        html.table(QStringLiteral("Evaluations to reach a median"),
                   {QStringLiteral("method"), QStringLiteral("target"), QStringLiteral("source"), QStringLiteral("evaluations")},
                   rows);
        rows.clear();
        for (const ComparisonBox &b : g.boxes)
            rows.push_back({q(b.method), QString::number(b.evaluations), QString::number(b.box.n),
                            ReportHtml::number(b.box.lowerWhisker), ReportHtml::number(b.box.lowerQuartile),
                            ReportHtml::number(b.box.median), ReportHtml::number(b.box.upperQuartile),
                            ReportHtml::number(b.box.upperWhisker),
                            b.finished ? QStringLiteral("finished") : QString()});
        html.table(QStringLiteral("Boxes (tables/comparison_boxes.csv)"),
                   {QStringLiteral("method"), QStringLiteral("evaluations"), QStringLiteral("n"),
                    QStringLiteral("lower whisker"), QStringLiteral("q1"), QStringLiteral("median"), QStringLiteral("q3"),
                    QStringLiteral("upper whisker"), QString()},
                   rows, true);
    }
    return true;
}

bool failuresSection(const QString &dir, const AnalysisFailures &failures, ReportHtml &html,
                     StudyReportSummary &summary, Error &error)
{
    html.heading(QStringLiteral("Locomotion under failures (thesis 4.3.3, Figs. 4.11–4.13)"));
    html.paragraph(QStringLiteral(
        "Each finished run scored its best gait under every scenario of up to %1 stuck at zero (failures.csv). "
        "A column is one CPG and training mode (the run's \"failures\" setting); each dot is one scenario's fitness, "
        "the mean over the column's runs; green is the healthy robot, yellow one failed module, red two (darker: more). "
        "The worst case of a column is the failure scenario with the lowest mean fitness (ringed).")
                       .arg(counted(failures.maxFailed, "module", "modules")));
    for (const std::string &robot : failures.robots) {
        ReportFigure figure{figureName("failures", robot),
                            q(robot) + QStringLiteral(": mean fitness per failure scenario, coloured by failed modules"), {}};
        if (!addFigure(dir, html, summary, figure, [&](QCustomPlot *plot) { drawFailureFigure(plot, failures, robot); },
                       error))
            return false;
    }
    QStringList header{QStringLiteral("robot"), QStringLiteral("CPG"), QStringLiteral("training"), QStringLiteral("runs"),
                       QStringLiteral("healthy"), QStringLiteral("worst case (modules)"), QStringLiteral("worst mean")};
    for (int k = 1; k <= failures.maxFailed; ++k)
        header << QStringLiteral("worst, %1 failed").arg(k);
    std::vector<QStringList> rows;
    for (const FailureColumn &c : failures.columns) {
        QStringList row{q(c.robot), q(c.cpg), q(c.training) + (c.context.empty() ? QString() : QLatin1Char(' ') + q(c.context)),
                        QString::number(c.runs)};
        const auto healthy = c.worstByCount.find(0);
        row << (healthy == c.worstByCount.end() ? QString()
                                                 : ReportHtml::number(c.points[static_cast<std::size_t>(healthy->second)].mean));
        if (c.worst >= 0) {
            const FailurePoint &w = c.points[static_cast<std::size_t>(c.worst)];
            row << (w.modules.empty() ? QStringLiteral("healthy") : q(w.modules)) << ReportHtml::number(w.mean);
        } else {
            row << QString() << QString();
        }
        for (int k = 1; k <= failures.maxFailed; ++k) {
            const auto it = c.worstByCount.find(k);
            row << (it == c.worstByCount.end() ? QString()
                                               : ReportHtml::number(c.points[static_cast<std::size_t>(it->second)].mean));
        }
        rows.push_back(row);
    }
    html.table(QStringLiteral("Worst case per column (tables/failures_worst.csv)"), header, rows);
    return true;
}

void provenanceSection(const AnalysisStudy &study, ReportHtml &html)
{
    html.heading(QStringLiteral("Provenance"));
    std::vector<QStringList> rows{
        {QStringLiteral("study"), q(study.name)},
        {QStringLiteral("kind"), q(study.kind)},
        {QStringLiteral("run by"), q(study.tool) + QLatin1Char(' ') + q(study.version)},
        {QStringLiteral("spec SHA-256"), q(study.specSha256)},
        {QStringLiteral("started"), q(study.started)},
        {QStringLiteral("fitness distance unit"), q(study.fitnessUnit)},
        {QStringLiteral("base seed"), QString::number(study.baseSeed)},
        {QStringLiteral("repeats"), QString::number(study.repeats)},
        {QStringLiteral("report by"), QStringLiteral("loco " LOCO_VERSION)},
    };
    html.table(QString(), {QStringLiteral("item"), QStringLiteral("value")}, rows);
    std::vector<QStringList> runs;
    for (const AnalysisRun &r : study.runs)
        runs.push_back({q(r.id), q(r.seed), QString::number(r.repeat), ReportHtml::number(r.bestFitness),
                        QString::number(r.trueEvaluations), ReportHtml::number(r.wallSeconds, 3)});
    html.table(QStringLiteral("Runs and their seeds (re-run one with loco optimize … --seed S)"),
               {QStringLiteral("run"), QStringLiteral("seed"), QStringLiteral("repeat"), QStringLiteral("best fitness"),
                QStringLiteral("true evaluations"), QStringLiteral("wall seconds")},
               runs, true);
    html.preformatted(QStringLiteral("study.json"),
                      QString::fromUtf8(QJsonDocument(study.spec).toJson(QJsonDocument::Indented)));
}

} // namespace

std::optional<StudyReportSummary> writeStudyReport(const QString &dir, const StudyReportOptions &options, Error &error,
                                                   bool *badInput)
{
    if (badInput)
        *badInput = true;
    auto study = loadStudy(dir);
    if (!study) {
        error = study.error();
        return std::nullopt;
    }
    if (badInput)
        *badInput = false;
    if (options.bins)
        study->options.bins = std::max(1, *options.bins);
    if (options.pMin)
        study->options.pMin = *options.pMin;

    StudyReportSummary summary;
    summary.finishedRuns = static_cast<int>(study->runs.size());
    summary.expectedRuns = study->expectedRuns();
    summary.partial = study->isPartial();

    const AnalysisResults results = analyseStudy(*study);
    if (const auto written = writeAnalysisTables(dir, results); !written) {
        error = written.error();
        return std::nullopt;
    }
    for (const auto &[name, text] : results.tables)
        summary.tables.append(q(name));

    ReportHtml html(q(study->name));
    if (summary.partial) {
        html.notice(QStringLiteral("Partial study: %1 of %2 runs finished%3. The analyses below cover the finished runs only.")
                        .arg(summary.finishedRuns)
                        .arg(summary.expectedRuns)
                        .arg(study->unfinishedRuns > 0
                                 ? QStringLiteral(" (%1 more started but not finished)").arg(study->unfinishedRuns)
                                 : QString()));
    } else {
        html.paragraph(QStringLiteral("Complete study: all %1 runs finished.").arg(summary.finishedRuns));
    }
    if (study->runs.empty())
        html.paragraph(QStringLiteral("No run has finished yet: nothing to analyse."));
    bool ok = true;
    if (results.sweep)
        ok = sweepSection(dir, *study, *results.sweep, html, summary, error);
    else if (results.comparison)
        ok = comparisonSection(dir, *study, *results.comparison, html, summary, error);
    else if (results.failures)
        ok = failuresSection(dir, *results.failures, html, summary, error);
    if (!ok)
        return std::nullopt;
    html.paragraph(QStringLiteral("Tables (CSV, in tables/): ") + summary.tables.join(QStringLiteral(", "))
                   + QStringLiteral(". Figures are also in figures/ as PNG and SVG."));
    provenanceSection(*study, html);

    const QString path = QDir(dir).filePath(QStringLiteral("report.html"));
    if (auto written = writeFileAtomically(path, html.toHtml().toUtf8()); !written) {
        error = Error{QDir::toNativeSeparators(path).toStdString(), 0, 0, written.error().message};
        return std::nullopt;
    }
    return summary;
}

Result<void> writeStudyReportHook(const QString &dir)
{
    Error e;
    if (writeStudyReport(dir, {}, e))
        return success();
    return e;
}

} // namespace loco
