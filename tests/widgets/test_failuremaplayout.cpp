// SPDX-License-Identifier: GPL-3.0-or-later
// The several-gait failure map in the studio on a 1366×768 screen, in
// English and in Czech: its column headers never overlap, every gait is
// named (in its header or in the key under the map), and the colour scale's
// title is read whole. On the offscreen platform the test gives itself a
// 1366×768 screen; under xvfb-run it uses the display's.
//
// Under xvfb-run, LOCO_GRAB_DIR=DIR also photographs the screen in each
// language (ImageMagick's `import -window root`) before the checks:
// DIR/failure-map-several-gaits-en.png and -cs.png, and then the Gaits
// dock's table, DIR/gait-table-en.png.
#include "languageswitcher.h"
#include "mainwindow.h"

#include "cpg/travellingwave.h"
#include "document/studiodocument.h"
#include "failures/failuremapplot.h"
#include "failures/failurepanel.h"
#include "gaits/gaitmeasurer.h"
#include "gaits/gaittable.h"
#include "plot/qcustomplotheader.h"

#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QProcess>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace loco;

namespace {

// Gaits as a project collects them: runs of several methods and an edit.
void addGaits(StudioDocument &doc)
{
    const Organism &snake5 = *doc.organism();
    const char *names[] = {"pso sine", "pso sine (2)", "fe-pso sine", "cmaes sine", "ga sine", "wave (edited)"};
    for (int i = 0; i < 6; ++i) {
        Gait gait = gaitFor(snake5, CpgKind::Sine, travellingWave(5, -3 + 0.4 * i, 0.3 + 0.04 * i, 0.1 + 0.015 * i));
        gait.duration = 2;
        doc.addGait({QString::fromLatin1(names[i]), gait});
    }
}

// What the map's top axis draws for each tick: its label's box, centred on
// the column like QCustomPlot places it, just above the cells.
std::vector<std::pair<QString, QRect>> headerRects(FailureMapPlot *map)
{
    std::vector<std::pair<QString, QRect>> rects;
    const QFontMetrics metrics(map->xAxis2->tickLabelFont());
    const auto ticks = qSharedPointerCast<QCPAxisTickerText>(map->xAxis2->ticker())->ticks();
    const int top = map->axisRect()->rect().top();
    for (auto it = ticks.begin(); it != ticks.end(); ++it) {
        if (it.value().isEmpty())
            continue;
        QRect box = metrics.boundingRect(QRect(), Qt::TextDontClip | Qt::AlignCenter, it.value());
        box.moveCenter(QPoint(qRound(map->xAxis2->coordToPixel(it.key())), 0));
        box.moveBottom(top - map->xAxis2->tickLabelPadding());
        rects.emplace_back(it.value(), box);
    }
    return rects;
}

} // namespace

class TestFailureMapLayout : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_settings = std::make_unique<QSettings>(m_dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        m_settings->clear();
    }

    void severalGaitsAreLegibleInTheDockAt1366x768()
    {
        const QSize screen = QGuiApplication::primaryScreen()->size();
        QCOMPARE(screen, QSize(1366, 768));
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(QStringLiteral(LOCO_SOURCE_DIR "/robots/snake5.grid")));
        addGaits(*window.document());
        for (QDockWidget *dock : window.findChildren<QDockWidget *>())
            if (dock->objectName() == QLatin1String("FailuresDock"))
                dock->raise();
        FailurePanel *panel = window.failurePanel();
        panel->setIncludeAllFittingGaits(true);
        panel->setMaxFailed(1);
        panel->setEvaluationSeconds(1);
        QSignalSpy done(panel, &FailurePanel::evaluationFinished);
        QVERIFY(panel->evaluateCombinations());
        QVERIFY(done.wait(300000));
        FailureMapPlot *map = panel->matrixPlot();
        QVERIFY(map->isVisible());
        QScrollArea *dockScroll = nullptr;
        for (QWidget *w = map->parentWidget(); w && !dockScroll; w = w->parentWidget())
            dockScroll = qobject_cast<QScrollArea *>(w);
        QVERIFY(dockScroll);
        qInfo("the map in the dock at %dx%d: %dx%d", screen.width(), screen.height(), map->width(), map->height());

        for (const char *language : {"en", "cs"}) {
            QVERIFY(languages.setLanguage(QString::fromLatin1(language)));
            // Let the new texts lay out the docks (layout requests are posted, one level at a time).
            for (int round = 0; round < 10; ++round) {
                QCoreApplication::sendPostedEvents();
                QCoreApplication::processEvents();
            }
            // The dock scrolls on this screen: bring the map into view, as a user would.
            dockScroll->ensureWidgetVisible(map, 0, 0);
            QCoreApplication::processEvents();
            map->replot();
            const QRect widget = map->rect();
            // What the dock lets the user see of the map (not what lies
            // beyond the dock's edge).
            const QRegion visible = map->visibleRegion();
            auto seen = [&visible](const QRect &r) { return QRegion(r).subtracted(visible).isEmpty(); };
            if (const QString dir = qEnvironmentVariable("LOCO_GRAB_DIR"); !dir.isEmpty()) {
                QTest::qWait(500); // painted
                const QString picture = QStringLiteral("%1/failure-map-several-gaits-%2.png").arg(dir, language);
                QCOMPARE(QProcess::execute(QStringLiteral("import"), {QStringLiteral("-window"), QStringLiteral("root"), picture}), 0);
            }

            // Headers: inside the map and apart from each other.
            const auto rects = headerRects(map);
            QVERIFY(!rects.empty());
            for (std::size_t i = 0; i < rects.size(); ++i) {
                QVERIFY2(widget.contains(rects[i].second) && seen(rects[i].second),
                         qPrintable(QStringLiteral("%1: header “%2” leaves the map").arg(language, rects[i].first)));
                for (std::size_t j = i + 1; j < rects.size(); ++j)
                    QVERIFY2(!rects[i].second.intersects(rects[j].second),
                             qPrintable(QStringLiteral("%1: headers “%2” and “%3” overlap")
                                            .arg(language, rects[i].first, rects[j].first)));
            }
            // Every gait is named: in its header, or in the key its number points to.
            const QStringList labels = map->columnLabels();
            QCOMPARE(labels.size(), 6);
            const QString key = map->columnKey();
            for (int g = 0; g < 6; ++g) {
                const QString name = map->matrix().gaitNames[static_cast<std::size_t>(g)];
                if (labels[g] == name)
                    continue;
                QVERIFY2(key.contains(QStringLiteral("%1: %2").arg(g + 1).arg(name)),
                         qPrintable(QStringLiteral("%1: gait %2 is named nowhere: %3").arg(language, name, key)));
            }
            // The key is in sight, and its lines fit the map's width.
            QVERIFY2(key.isEmpty() || seen(map->columnKeyRect()),
                     qPrintable(QStringLiteral("%1: the key is cut off").arg(language)));
            const QFontMetrics keyFont(map->xAxis2->tickLabelFont()); // the key's font
            for (const QString &line : key.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
                QVERIFY2(keyFont.horizontalAdvance(line) <= widget.width(), qPrintable(line));

            // The colour scale's title, as laid out, is the whole title, and
            // each of its lines fits along the scale.
            QCPAxis *scale = map->colorScale()->axis();
            const QString title = scale->label();
            QCOMPARE(QString(title).replace(QLatin1Char('\n'), QLatin1Char(' ')), FailureMapPlot::scaleTitle());
            const QFontMetrics titleFont(scale->labelFont());
            const int length = map->colorScale()->rect().height();
            for (const QString &line : title.split(QLatin1Char('\n')))
                QVERIFY2(titleFont.horizontalAdvance(line) <= length,
                         qPrintable(QStringLiteral("%1: “%2” is %3 px along a %4 px scale")
                                        .arg(language, line)
                                        .arg(titleFont.horizontalAdvance(line))
                                        .arg(length)));
            // ... and the title, at the scale's outer edge, is in sight.
            const QRect outer = map->colorScale()->outerRect();
            const int across = titleFont.lineSpacing() * static_cast<int>(title.count(QLatin1Char('\n')) + 1);
            const QRect titleBox(outer.right() - across, map->colorScale()->rect().top(), across,
                                 map->colorScale()->rect().height());
            QVERIFY2(across < outer.width() && widget.contains(titleBox) && seen(titleBox),
                     qPrintable(QStringLiteral("%1: the scale's title is cut (%2 px of it, the map shows %3)")
                                    .arg(language)
                                    .arg(across)
                                    .arg(visible.boundingRect().right() - titleBox.left())));
        }

        // With LOCO_GRAB_DIR, a picture of the Gaits dock's table too, once simulated.
        if (const QString dir = qEnvironmentVariable("LOCO_GRAB_DIR"); !dir.isEmpty()) {
            QVERIFY(languages.setLanguage(QStringLiteral("en")));
            auto *table = window.findChild<GaitTable *>();
            QVERIFY(table);
            QSignalSpy idle(table->measurer(), &GaitMeasurer::idle);
            if (table->measurer()->isBusy())
                QVERIFY(idle.wait(300000));
            for (QDockWidget *dock : window.findChildren<QDockWidget *>())
                if (dock->objectName() == QLatin1String("GaitsDock"))
                    dock->raise();
            QTest::qWait(500);
            QCOMPARE(QProcess::execute(QStringLiteral("import"),
                                       {QStringLiteral("-window"), QStringLiteral("root"), dir + QStringLiteral("/gait-table-en.png")}),
                     0);
        }
    }

private:
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
};

int main(int argc, char **argv)
{
    // Offscreen, a screen of the laptop's size (the platform reads it from
    // a configuration file named in its arguments).
    QTemporaryDir config;
    if (qgetenv("QT_QPA_PLATFORM") == "offscreen") {
        const QString path = config.filePath(QStringLiteral("screen.json"));
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly))
            return 1;
        file.write(R"({"screens": [{"name": "laptop", "x": 0, "y": 0, "width": 1366, "height": 768,
                       "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})");
        file.close();
        qputenv("QT_QPA_PLATFORM", "offscreen:configfile=" + path.toLocal8Bit());
    }
    QApplication app(argc, argv);
    TestFailureMapLayout test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_failuremaplayout.moc"
