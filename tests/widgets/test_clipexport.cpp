// SPDX-License-Identifier: GPL-3.0-or-later
// Clip export from the studio: the background job renders and encodes with
// the real ffmpeg while the GUI thread keeps running; Cancel leaves no file.
#include "clip/clipexportdialog.h"
#include "clip/clipexportjob.h"

#include "cpg/travellingwave.h"
#include "gait/gait.h"
#include "organism/gridfile.h"
#include "render/camera.h"
#include "render/clipencoder.h"

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <numbers>

using namespace loco;

namespace {

Organism snake5()
{
    return loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid").organism;
}

Gait waveGait(const Organism &organism)
{
    return gaitFor(organism, CpgKind::Sine, travellingWave(organism.moduleCount(), -3.0, std::numbers::pi / 5, 0.2));
}

// A start view like the studio's: the default angles, far enough to see the
// whole snake.
Camera startCamera()
{
    Camera camera;
    camera.target = {0.2, 0.0, 0.05};
    camera.distance = 1.2;
    return camera;
}

std::unique_ptr<ClipExportJob> makeJob(const ClipSettings &settings)
{
    const Organism organism = snake5();
    const Gait gait = waveGait(organism);
    return std::make_unique<ClipExportJob>(organism, gait, FailureScenario{}, gait.config, startCamera(), settings);
}

// ffprobe's decoded frame count and size: "frames,width,height".
QString probe(const QString &path)
{
    QProcess ffprobe;
    ffprobe.start(QStandardPaths::findExecutable(QStringLiteral("ffprobe")),
                  {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-count_frames"),
                   QStringLiteral("-select_streams"), QStringLiteral("v:0"), QStringLiteral("-show_entries"),
                   QStringLiteral("stream=nb_read_frames,width,height"), QStringLiteral("-of"),
                   QStringLiteral("csv=p=0"), path});
    if (!ffprobe.waitForFinished(60000))
        return QStringLiteral("ffprobe hung");
    const QStringList v = QString::fromUtf8(ffprobe.readAllStandardOutput()).trimmed().split(QLatin1Char(','));
    // csv order is the stream's field order: width, height, nb_read_frames.
    return v.size() == 3 ? v[2] + QLatin1Char(',') + v[0] + QLatin1Char(',') + v[1] : QStringLiteral("unreadable");
}

QByteArray head(const QString &path, int bytes)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.read(bytes) : QByteArray();
}

QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::System, QDir::Name);
}

// Measures the longest pause between ticks of a GUI-thread timer: the
// event loop's responsiveness while work runs elsewhere.
class GapMeter
{
public:
    GapMeter()
    {
        m_timer.setInterval(10);
        QObject::connect(&m_timer, &QTimer::timeout, [this] {
            m_longest = std::max(m_longest, m_clock.restart());
            ++m_ticks;
        });
        m_clock.start();
        m_timer.start();
    }
    qint64 longestGapMs() const { return std::max(m_longest, m_clock.elapsed()); }
    int ticks() const { return m_ticks; }

private:
    QTimer m_timer;
    QElapsedTimer m_clock;
    qint64 m_longest = 0;
    int m_ticks = 0;
};

} // namespace

class TestClipExport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void defaultSizeIsTheViewsCapped();
    void jobWritesGifWhileGuiStaysResponsive();
    void cancelRemovesPartialOutput();
    void dialogFollowsExtensionAndExportsMp4();
    void dialogCancelStopsTheExport();
};

void TestClipExport::defaultSizeIsTheViewsCapped()
{
    QCOMPARE(ClipExportDialog::defaultSize(QSize(640, 480)), QSize(640, 480));
    QCOMPARE(ClipExportDialog::defaultSize(QSize(2560, 1440)), QSize(1280, 720));
    QCOMPARE(ClipExportDialog::defaultSize(QSize(1000, 1000)), QSize(720, 720));
    QCOMPARE(ClipExportDialog::defaultSize(QSize(0, 0)), QSize(640, 480)); // a view never shown
}

void TestClipExport::jobWritesGifWhileGuiStaysResponsive()
{
    if (!ClipEncoder::isAvailable())
        QSKIP("ffmpeg is not installed");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    ClipSettings settings;
    settings.fileName = dir.filePath(QStringLiteral("walk.gif"));
    settings.seconds = 2.0;
    settings.fps = 10;
    settings.width = 160;
    settings.height = 120;
    auto job = makeJob(settings);
    QCOMPARE(job->expectedFrames(), 20);
    QSignalSpy progress(job.get(), &ClipExportJob::progress);
    QSignalSpy finished(job.get(), &ClipExportJob::finished);
    QSignalSpy failed(job.get(), &ClipExportJob::failed);

    GapMeter meter;
    QVERIFY(job->start());
    QVERIFY(job->isRunning());
    QVERIFY2(finished.wait(120000), qPrintable(failed.isEmpty() ? QString() : failed.first().first().toString()));
    const qint64 gap = meter.longestGapMs();
    qInfo("longest GUI-thread gap while exporting: %lld ms over %d ticks", gap, meter.ticks());
    QVERIFY2(gap <= 500, qPrintable(QStringLiteral("the GUI thread stalled for %1 ms").arg(gap)));
    QVERIFY(meter.ticks() > 5);
    QVERIFY(!job->isRunning());
    QCOMPARE(finished.first().at(0).toString(), settings.fileName);
    QCOMPARE(finished.first().at(1).toInt(), 20);
    QVERIFY(progress.size() >= 20);
    QCOMPARE(progress.last().at(0).toInt(), 20);
    QCOMPARE(head(settings.fileName, 6), QByteArray("GIF89a"));
    QCOMPARE(probe(settings.fileName), QStringLiteral("20,160,120"));
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("walk.gif")});
}

void TestClipExport::cancelRemovesPartialOutput()
{
    if (!ClipEncoder::isAvailable())
        QSKIP("ffmpeg is not installed");
    QTemporaryDir dir;
    ClipSettings settings;
    settings.fileName = dir.filePath(QStringLiteral("long.mp4"));
    settings.seconds = 120.0; // far longer than the test waits
    settings.fps = 25;
    settings.width = 320;
    settings.height = 240;
    // An export over an existing clip must not harm it when cancelled.
    {
        QFile old(settings.fileName);
        QVERIFY(old.open(QIODevice::WriteOnly));
        old.write("old clip");
    }
    auto job = makeJob(settings);
    QSignalSpy progress(job.get(), &ClipExportJob::progress);
    QSignalSpy cancelled(job.get(), &ClipExportJob::cancelled);
    QSignalSpy finished(job.get(), &ClipExportJob::finished);
    QVERIFY(job->start());
    QTRY_VERIFY_WITH_TIMEOUT(progress.size() >= 3, 60000);
    // Frames are being written into the temporary file by now.
    QCOMPARE(entries(dir.path()).size(), 2);
    job->cancel();
    QVERIFY(cancelled.wait(30000));
    QVERIFY(finished.isEmpty());
    QVERIFY(!job->isRunning());
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("long.mp4")});
    QCOMPARE(head(settings.fileName, 100), QByteArray("old clip"));

    // Destroying a running job (the dialog closing) cancels and joins too.
    QFile::remove(settings.fileName);
    auto again = makeJob(settings);
    QSignalSpy started(again.get(), &ClipExportJob::progress);
    QVERIFY(again->start());
    QTRY_VERIFY_WITH_TIMEOUT(!started.isEmpty(), 60000);
    again.reset();
    QVERIFY(entries(dir.path()).isEmpty());
}

void TestClipExport::dialogFollowsExtensionAndExportsMp4()
{
    const Organism organism = snake5();
    const Gait gait = waveGait(organism);
    ClipExportDialog dialog(organism, gait, FailureScenario{}, gait.config, startCamera(), QSize(1920, 1080));
    QCOMPARE(dialog.widthBox()->value(), 1280);
    QCOMPARE(dialog.heightBox()->value(), 720);
    QVERIFY(dialog.fileEdit()->text().endsWith(QStringLiteral("snake5.gif")));
    QCOMPARE(dialog.formatBox()->currentIndex(), 0);

    QTemporaryDir dir;
    const QString mp4 = dir.filePath(QStringLiteral("walk.mp4"));
    dialog.setFileName(mp4);
    QCOMPARE(dialog.formatBox()->currentIndex(), 1); // the extension picks the format
    dialog.fileEdit()->setText(dir.filePath(QStringLiteral("walk.avi")));
    QVERIFY(!dialog.exportButton()->isEnabled());
    dialog.setFileName(mp4);
    // Choosing GIF rewrites the extension; choosing MP4 again restores it.
    dialog.formatBox()->setCurrentIndex(0);
    Q_EMIT dialog.formatBox()->activated(0);
    QCOMPARE(dialog.fileEdit()->text(), dir.filePath(QStringLiteral("walk.gif")));
    dialog.formatBox()->setCurrentIndex(1);
    Q_EMIT dialog.formatBox()->activated(1);
    QCOMPARE(dialog.fileEdit()->text(), mp4);

    if (!ClipEncoder::isAvailable()) {
        QVERIFY(!dialog.exportButton()->isEnabled());
        QSKIP("ffmpeg is not installed");
    }
    QVERIFY(dialog.exportButton()->isEnabled());
    dialog.secondsBox()->setValue(1.0);
    dialog.fpsBox()->setValue(10);
    dialog.widthBox()->setValue(161); // odd: padded to even in the MP4
    dialog.heightBox()->setValue(120);
    dialog.show();
    QSignalSpy exported(&dialog, &ClipExportDialog::exported);
    GapMeter meter;
    QTest::mouseClick(dialog.exportButton(), Qt::LeftButton);
    QVERIFY(dialog.isExporting());
    QVERIFY(!dialog.exportButton()->isEnabled());
    QVERIFY2(exported.wait(120000), qPrintable(dialog.statusLabel()->text()));
    QVERIFY(meter.longestGapMs() <= 500);
    QCOMPARE(exported.first().first().toString(), mp4);
    QCOMPARE(head(mp4, 8).mid(4), QByteArray("ftyp"));
    QCOMPARE(probe(mp4), QStringLiteral("10,162,120"));
    // It stays open to say where the clip went; Close ends it.
    QVERIFY(dialog.isVisible());
    QVERIFY2(dialog.statusLabel()->text().contains(QStringLiteral("Saved 10 frame")), qPrintable(dialog.statusLabel()->text()));
    QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
    QVERIFY(!dialog.isVisible());
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
}

void TestClipExport::dialogCancelStopsTheExport()
{
    if (!ClipEncoder::isAvailable())
        QSKIP("ffmpeg is not installed");
    const Organism organism = snake5();
    const Gait gait = waveGait(organism);
    ClipExportDialog dialog(organism, gait, FailureScenario{}, gait.config, startCamera(), QSize(320, 240));
    QTemporaryDir dir;
    const QString gif = dir.filePath(QStringLiteral("long.gif"));
    dialog.setFileName(gif);
    dialog.secondsBox()->setValue(120);
    dialog.show();
    QTest::mouseClick(dialog.exportButton(), Qt::LeftButton);
    QVERIFY(dialog.job());
    QSignalSpy cancelled(dialog.job(), &ClipExportJob::cancelled);
    QTRY_VERIFY_WITH_TIMEOUT(dialog.progressBar()->value() >= 2, 60000);
    QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
    QVERIFY(cancelled.wait(30000));
    QVERIFY(!dialog.isExporting());
    QVERIFY(dialog.isVisible()); // Cancel stopped the export, not the dialog
    QVERIFY(dialog.exportButton()->isEnabled());
    QVERIFY(entries(dir.path()).isEmpty());
    // A second Cancel closes it.
    QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
    QVERIFY(!dialog.isVisible());
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
}

QTEST_MAIN(TestClipExport)
#include "test_clipexport.moc"
