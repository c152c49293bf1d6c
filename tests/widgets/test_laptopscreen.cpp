// SPDX-License-Identifier: GPL-3.0-or-later
// The studio on a 1366×768 laptop screen (Qt's offscreen platform with a
// virtual screen of that size), in English and in Czech: with a robot
// connected (the real loco-robotd, keyed, so the Hardware dock says its
// longest things) and simulated signals, every dock is raised in turn and
// no text may be cut or elided, no field cut off, no plot's legend or axes
// out of view. Each problem names the widget, its dock and its text.
// Set LOCO_GRAB_DIR to also write a PNG of the window per dock there.
#include "clippedtexts.h"

#include "languageswitcher.h"
#include "mainwindow.h"

#include "editor/shapelibrary.h"
#include "failures/signalsplot.h"
#include "hardware/hardwarepanel.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace loco;

namespace {

constexpr int kWaitMs = 20000;

// A keyed loco-robotd on 127.0.0.1, any free port; killed with the object.
class Robotd
{
public:
    Robotd(const QString &robot, const QString &keyFile)
    {
        m_process.start(QStringLiteral(LOCO_ROBOTD),
                        {QStringLiteral("--robot"), robot, QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"),
                         QStringLiteral("--key-file"), keyFile, QStringLiteral("--quiet")});
        QElapsedTimer clock;
        clock.start();
        QByteArray out;
        while (clock.elapsed() < kWaitMs && !out.contains('\n') && m_process.state() != QProcess::NotRunning) {
            m_process.waitForReadyRead(100);
            out += m_process.readAllStandardOutput();
        }
        const QString line = QString::fromUtf8(out).trimmed();
        if (line.startsWith(QLatin1String("listening ")))
            m_url = line.mid(10);
    }
    ~Robotd()
    {
        m_process.kill();
        m_process.waitForFinished(5000);
    }
    QString url() const { return m_url; }

private:
    QProcess m_process;
    QString m_url;
};

QString robot(const char *name)
{
    return QStringLiteral(LOCO_SOURCE_DIR "/robots/%1.grid").arg(QLatin1String(name));
}

// The window's layout settles over a few event loop turns (docks, splitters, plots).
void settle()
{
    for (int i = 0; i < 5; ++i) {
        QTest::qWait(20);
        QApplication::processEvents();
    }
}

} // namespace

class TestLaptopScreen : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        qputenv("XDG_CONFIG_HOME", m_dir.filePath(QStringLiteral("config")).toLocal8Bit());
        qputenv("XDG_DATA_HOME", m_dir.filePath(QStringLiteral("data")).toLocal8Bit());
        const QScreen *screen = QGuiApplication::primaryScreen();
        QVERIFY(screen);
        QCOMPARE(screen->geometry().size(), QSize(1366, 768));
    }

    void everyDockShowsAllItsTexts_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<bool>("switchedLive"); // started in English, then Settings ▸ Language
        QTest::addColumn<bool>("narrowest");    // each dock as narrow as the user can drag it
        QTest::newRow("English") << QStringLiteral("en") << false << false;
        QTest::newRow("Czech") << QStringLiteral("cs") << false << false;
        QTest::newRow("Czech, switched to") << QStringLiteral("cs") << true << false;
        QTest::newRow("English, narrowest docks") << QStringLiteral("en") << false << true;
        QTest::newRow("Czech, narrowest docks") << QStringLiteral("cs") << false << true;
    }

    void everyDockShowsAllItsTexts()
    {
        QFETCH(QString, language);
        QFETCH(bool, switchedLive);
        QFETCH(bool, narrowest);
        QSettings settings(m_dir.filePath(QStringLiteral("settings-%1.ini").arg(QTest::currentDataTag())),
                           QSettings::IniFormat);
        LanguageSwitcher languages;
        QVERIFY(languages.setLanguage(switchedLive ? QStringLiteral("en") : language));
        MainWindow window(settings, languages);
        // As a window manager-free X server shows it: the whole available screen.
        window.setGeometry(QGuiApplication::primaryScreen()->availableGeometry());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(robot("cross")));
        if (switchedLive) {
            settle();
            QVERIFY(languages.setLanguage(language));
        }

        // The Hardware dock at its wordiest: a keyed robot this studio has not paired with.
        Robotd robotd(robot("cross"), m_dir.filePath(QStringLiteral("robot-%1.key").arg(language)));
        QVERIFY(!robotd.url().isEmpty());
        HardwarePanel *hardware = window.hardwarePanel();
        hardware->urlBox()->setCurrentText(robotd.url());
        hardware->connectToRobot();
        QTRY_VERIFY_WITH_TIMEOUT(hardware->isConnected(), kWaitMs);
        // Signals of the current gait, so their plots have legends.
        QVERIFY(window.signalsPlot()->simulate(*window.document(), 5));
        QTRY_VERIFY_WITH_TIMEOUT(!window.signalsPlot()->isSimulating(), kWaitMs);

        QStringList problems;
        const QString grabs = qEnvironmentVariable("LOCO_GRAB_DIR");
        for (QDockWidget *dock : window.findChildren<QDockWidget *>()) {
            dock->raise();
            if (narrowest && window.dockWidgetArea(dock) != Qt::BottomDockWidgetArea)
                window.resizeDocks({dock}, {1}, Qt::Horizontal); // the layout keeps its minimum
            settle();
            problems += testsupport::clippedTexts(dock);
            if (!grabs.isEmpty())
                window.grab().save(QDir(grabs).filePath(QStringLiteral("%1-%2.png").arg(QTest::currentDataTag(), dock->objectName())));
        }
        for (const QString &problem : problems)
            qWarning("%s", qPrintable(problem));
        QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("%1 texts or plots cannot be read (above)").arg(problems.size())));
    }
};

// A virtual 1366×768 screen, before the application exists; or, with
// QT_QPA_PLATFORM=xcb, an X server of that size (xvfb-run -s "-screen 0 1366x768x24").
int main(int argc, char **argv)
{
    if (qEnvironmentVariable("QT_QPA_PLATFORM", QStringLiteral("offscreen")) != QLatin1String("offscreen")) {
        QApplication app(argc, argv);
        TestLaptopScreen test;
        return QTest::qExec(&test, argc, argv);
    }
    QTemporaryDir config;
    const QString path = config.filePath(QStringLiteral("screen.json"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(R"({"screens": [{"name": "laptop", "x": 0, "y": 0, "width": 1366, "height": 768,
                      "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})") < 0)
        return 1;
    file.close();
    qputenv("QT_QPA_PLATFORM", ("offscreen:configfile=" + path).toLocal8Bit());
    QApplication app(argc, argv);
    TestLaptopScreen test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_laptopscreen.moc"
