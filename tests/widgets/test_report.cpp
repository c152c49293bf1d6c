// SPDX-License-Identifier: GPL-3.0-or-later
// The study report end to end: small study directories written here by hand
// (the study-directory contract), then report.html, the PNG/SVG figures and
// the CSV tables it writes — through the library and through `loco report`.
#include "report/studyreport.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

namespace {

void writeFile(const QString &path, const QByteArray &text)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    QVERIFY2(file.open(QIODevice::WriteOnly), qPrintable(path));
    file.write(text);
}

QByteArray readFile(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QByteArray historyCsv(const QList<int> &evaluations, const QList<double> &best)
{
    QByteArray csv = "iteration,true_evaluations,estimated_evaluations,best,mean,std,elapsed_seconds,remaining_seconds\n";
    for (int i = 0; i < evaluations.size(); ++i)
        csv += QByteArray::number(i + 1) + ',' + QByteArray::number(evaluations[i]) + ",0,"
               + QByteArray::number(best[i], 'g', 17) + ",0,0," + QByteArray::number(i) + ",0\n";
    return csv;
}

void writeRun(const QString &dir, const QString &id, const QString &robot, const QString &cpg, const QString &method,
              const QString &settings, int repeat, double best, double seconds, const QByteArray &history,
              const QByteArray &failures = {})
{
    const QString folder = dir + QStringLiteral("/runs/") + id;
    writeFile(folder + "/history.csv", history);
    if (!failures.isEmpty())
        writeFile(folder + "/failures.csv", failures);
    writeFile(folder + "/run.json",
              QStringLiteral("{\"id\":\"%1\",\"group\":\"g\",\"robot\":\"%2\",\"robot_hash\":\"00\",\"cpg\":\"%3\","
                             "\"method\":\"%4\",\"settings\":%5,\"repeat\":%6,\"seed\":\"%7\","
                             "\"budget\":{\"iterations\":4},\"seconds\":10,\"best_fitness\":%8,"
                             "\"true_evaluations\":0,\"estimated_evaluations\":0,\"iterations\":4,\"wall_seconds\":%9}")
                  .arg(id, robot, cpg, method, settings)
                  .arg(repeat)
                  .arg(1000 + repeat)
                  .arg(best, 0, 'g', 17)
                  .arg(seconds, 0, 'g', 17)
                  .toUtf8());
}

const QByteArray kProvenance =
    "\"provenance\":{\"tool\":\"loco\",\"version\":\"0.1.0\",\"spec_sha256\":\"cafe0123\",\"started\":\"2024-01-01T00:00:00Z\"}";

void writeSweep(const QString &dir, bool partial)
{
    writeFile(dir + "/study.json",
              "{\"name\":\"rmin sweep\",\"kind\":\"sweep\",\"base_seed\":7,\"repeats\":5,"
              "\"robots\":[\"robots/snake3.grid\"],\"cpgs\":[\"sine\",\"nonlinear\"],\"methods\":[\"fe-pso\"],"
              "\"settings\":{\"r_min\":[1,0.9,0.8,0.7]},\"baseline\":{\"r_min\":1},"
              + kProvenance + "}");
    const QList<double> rmin{1, 0.9, 0.8, 0.7};
    for (const QString &cpg : {QStringLiteral("sine"), QStringLiteral("nonlinear")}) {
        for (int r = 0; r < rmin.size(); ++r) {
            for (int k = 0; k < 5; ++k) {
                if (partial && cpg == QLatin1String("nonlinear") && r == 3)
                    continue;
                const double best = 1.0 - 0.25 * r * r * 0.3 + 0.05 * ((k * 7) % 5);
                writeRun(dir, QStringLiteral("snake3-%1-fe-pso-r_min=%2-rep0%3").arg(cpg).arg(rmin[r]).arg(k),
                         QStringLiteral("robots/snake3.grid"), cpg, QStringLiteral("fe-pso"),
                         QStringLiteral("{\"r_min\":%1}").arg(rmin[r]), k, best, 10.0 - 1.5 * r + 0.1 * k,
                         historyCsv({20}, {best}));
            }
        }
    }
}

void writeComparison(const QString &dir)
{
    writeFile(dir + "/study.json",
              "{\"name\":\"pso vs ga\",\"kind\":\"comparison\",\"base_seed\":1,\"repeats\":6,"
              "\"robots\":[\"robots/snake5.grid\"],\"cpgs\":[\"sine\"],\"methods\":[\"pso\",\"ga\"],"
              "\"report\":{\"bins\":10}," + kProvenance + "}");
    for (int k = 0; k < 6; ++k) {
        QList<int> pe, ge;
        QList<double> pb, gb;
        for (int i = 1; i <= 20; ++i) {
            pe << 20 * i;
            pb << 1.0 - 1.0 / (1 + 0.2 * i + 0.05 * k);
        }
        for (int i = 1; i <= 10; ++i) {
            ge << 90 * i;
            gb << 0.9 - 0.9 / (1 + 0.15 * i + 0.02 * k);
        }
        writeRun(dir, QStringLiteral("snake5-sine-pso-rep0%1").arg(k), QStringLiteral("robots/snake5.grid"),
                 QStringLiteral("sine"), QStringLiteral("pso"), QStringLiteral("{}"), k, pb.back(), 5, historyCsv(pe, pb));
        writeRun(dir, QStringLiteral("snake5-sine-ga-rep0%1").arg(k), QStringLiteral("robots/snake5.grid"),
                 QStringLiteral("sine"), QStringLiteral("ga"), QStringLiteral("{}"), k, gb.back(), 5, historyCsv(ge, gb));
    }
}

void writeFailures(const QString &dir)
{
    writeFile(dir + "/study.json",
              "{\"name\":\"failures\",\"kind\":\"failures\",\"base_seed\":1,\"repeats\":3,\"max_failed\":2,"
              "\"robots\":[\"robots/snake3.grid\"],\"cpgs\":[\"sine\",\"nonlinear\"],\"methods\":[\"pso\"],"
              "\"settings\":{\"failures\":[\"none\",\"all:2\",\"random:2:5\"]}," + kProvenance + "}");
    const QStringList modes{QStringLiteral("none"), QStringLiteral("all:2"), QStringLiteral("random:2:5")};
    const QList<QByteArray> scenarios{"", "0", "1", "2", "0 1", "0 2", "1 2"};
    for (const QString &cpg : {QStringLiteral("sine"), QStringLiteral("nonlinear")}) {
        for (int m = 0; m < modes.size(); ++m) {
            for (int k = 0; k < 3; ++k) {
                QByteArray csv = "scenario,failed_count,failed_modules,fitness\n";
                for (int s = 0; s < scenarios.size(); ++s) {
                    const int failed = scenarios[s].isEmpty() ? 0 : int(scenarios[s].count(' ')) + 1;
                    const double fitness = 1.2 - 0.3 * failed + 0.1 * m * failed - 0.02 * s + 0.01 * k;
                    csv += QByteArray::number(s) + ',' + QByteArray::number(failed) + ",\"" + scenarios[s] + "\","
                           + QByteArray::number(fitness, 'g', 17) + '\n';
                }
                writeRun(dir, QStringLiteral("snake3-%1-pso-failures=%2-rep0%3").arg(cpg, modes[m]).arg(k),
                         QStringLiteral("robots/snake3.grid"), cpg, QStringLiteral("pso"),
                         QStringLiteral("{\"failures\":\"%1\"}").arg(modes[m]), k, 1.2, 5, historyCsv({20}, {1.2}), csv);
            }
        }
    }
}

// The figure files exist, the PNG has content (many colours, not one flat
// background) and the SVG is a real drawing.
void checkFigures(const QString &dir, const loco::StudyReportSummary &summary, const QByteArray &html)
{
    QVERIFY(!summary.figures.isEmpty());
    for (const QString &name : summary.figures) {
        const QString png = dir + "/figures/" + name + ".png";
        QImage image(png);
        QVERIFY2(!image.isNull(), qPrintable(png));
        QCOMPARE(image.width(), 900);
        QSet<QRgb> colours;
        int nonWhite = 0;
        for (int y = 0; y < image.height(); y += 2) {
            for (int x = 0; x < image.width(); x += 2) {
                const QRgb c = image.pixel(x, y);
                colours.insert(c);
                nonWhite += c != qRgb(255, 255, 255);
            }
        }
        QVERIFY2(colours.size() > 8, qPrintable(png));
        QVERIFY2(nonWhite > 2000, qPrintable(QStringLiteral("%1: only %2 drawn pixels").arg(png).arg(nonWhite)));
        const QByteArray svg = readFile(dir + "/figures/" + name + ".svg");
        QVERIFY2(svg.contains("<svg") && svg.size() > 2000, qPrintable(name));
        QVERIFY2(html.contains("id=\"" + name.toUtf8() + "\""), qPrintable(name));
        QVERIFY2(html.contains("figures/" + name.toUtf8() + ".svg"), qPrintable(name));
    }
    QCOMPARE(int(html.count("data:image/png;base64,")), int(summary.figures.size()));
    QVERIFY(!html.contains("<img src=\"figures/")); // self-contained
    QVERIFY(html.contains("cafe0123"));             // provenance
    QVERIFY(html.contains("1002"));                 // a run's seed (1000 + repeat)
}

} // namespace

class TestReport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sweepReport()
    {
        QTemporaryDir dir;
        writeSweep(dir.path(), false);
        loco::Error error;
        const auto summary = loco::writeStudyReport(dir.path(), {}, error);
        QVERIFY2(summary, error.toString().c_str());
        QVERIFY(!summary->partial);
        QCOMPARE(summary->finishedRuns, 40);
        QCOMPARE(summary->figures.size(), 2); // one per CPG series
        const QByteArray html = readFile(dir.filePath("report.html"));
        checkFigures(dir.path(), *summary, html);
        QVERIFY(html.contains("Welch"));
        QVERIFY(html.contains("Table 4.1"));
        QVERIFY(html.contains("Complete study"));
        QVERIFY(QFile::exists(dir.filePath("tables/sweep.csv")));
        QVERIFY(readFile(dir.filePath("tables/sweep_choice.csv")).contains("snake3,sine,fe-pso,,r_min="));
    }

    void partialSweepSaysSo()
    {
        QTemporaryDir dir;
        writeSweep(dir.path(), true);
        loco::Error error;
        const auto summary = loco::writeStudyReport(dir.path(), {}, error);
        QVERIFY2(summary, error.toString().c_str());
        QVERIFY(summary->partial);
        QVERIFY(readFile(dir.filePath("report.html")).contains("Partial study: 35 of 40 runs finished"));
    }

    void comparisonReport()
    {
        QTemporaryDir dir;
        writeComparison(dir.path());
        loco::Error error;
        const auto summary = loco::writeStudyReport(dir.path(), {}, error);
        QVERIFY2(summary, error.toString().c_str());
        QCOMPARE(summary->figures.size(), 2); // boxes and medians
        const QByteArray html = readFile(dir.filePath("report.html"));
        checkFigures(dir.path(), *summary, html);
        QVERIFY(html.contains("type 7"));
        QVERIFY(html.contains("equal parts"));
        // ga ends at 900 evaluations, pso at 400: at bin 900 pso's box shows its final results.
        const QList<QByteArray> boxes = readFile(dir.filePath("tables/comparison_boxes.csv")).split('\n');
        const auto row = [&](const QByteArray &start) {
            for (const QByteArray &line : boxes) {
                if (line.startsWith(start))
                    return line;
            }
            return QByteArray();
        };
        QVERIFY(row("snake5 sine,pso,900,6,").endsWith(",1"));
        QVERIFY(row("snake5 sine,ga,900,6,").endsWith(",0"));
        QVERIFY(row("snake5 sine,pso,360,6,").endsWith(",0"));
    }

    void failureReport()
    {
        QTemporaryDir dir;
        writeFailures(dir.path());
        loco::Error error;
        const auto summary = loco::writeStudyReport(dir.path(), {}, error);
        QVERIFY2(summary, error.toString().c_str());
        QCOMPARE(summary->figures.size(), 1); // one robot
        const QByteArray html = readFile(dir.filePath("report.html"));
        checkFigures(dir.path(), *summary, html);
        QVERIFY(html.contains("worst"));
        // The failure colours reach the PNG: some pixel is the healthy green, one the two-failure red.
        const QImage image(dir.filePath("figures/" + summary->figures.front() + ".png"));
        bool green = false;
        bool red = false;
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                const QRgb c = image.pixel(x, y);
                green |= c == qRgb(40, 170, 60);
                red |= c == qRgb(215, 40, 30);
            }
        }
        QVERIFY(green);
        QVERIFY(red);
        const QByteArray worst = readFile(dir.filePath("tables/failures_worst.csv"));
        QCOMPARE(int(worst.trimmed().count('\n')), 6); // header + 2 CPGs x 3 modes
    }

    void cliWritesTheReport()
    {
        QTemporaryDir dir;
        writeComparison(dir.path());
        QProcess loco;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("QT_QPA_PLATFORM")); // main.cpp must pick offscreen itself
        loco.setProcessEnvironment(env);
        loco.start(QStringLiteral(LOCO_BIN), {QStringLiteral("report"), dir.path(), QStringLiteral("--bins"), QStringLiteral("5")});
        QVERIFY(loco.waitForFinished(60000));
        QCOMPARE(loco.exitCode(), 0);
        QVERIFY2(loco.readAllStandardOutput().contains("complete study, 12 of 12 runs"), "summary line");
        QVERIFY(QFile::exists(dir.filePath("report.html")));
        QCOMPARE(int(readFile(dir.filePath("tables/comparison_boxes.csv")).trimmed().count('\n')), 10); // 5 bins x 2

        // A malformed history is bad input (2), named with its line.
        writeFile(dir.filePath("runs/snake5-sine-ga-rep03/history.csv"),
                  "iteration,true_evaluations,estimated_evaluations,best,mean,std,elapsed_seconds,remaining_seconds\n1,x,0,1,0,0,0,0\n");
        loco.start(QStringLiteral(LOCO_BIN), {QStringLiteral("report"), dir.path()});
        QVERIFY(loco.waitForFinished(60000));
        QCOMPARE(loco.exitCode(), 2);
        const QByteArray err = loco.readAllStandardError();
        QVERIFY2(err.contains("snake5-sine-ga-rep03") && err.contains("history.csv:2:3:"), err.constData());

        loco.start(QStringLiteral(LOCO_BIN), {QStringLiteral("report"), dir.filePath("missing")});
        QVERIFY(loco.waitForFinished(60000));
        QCOMPARE(loco.exitCode(), 2);
    }
};

QTEST_MAIN(TestReport)
#include "test_report.moc"
