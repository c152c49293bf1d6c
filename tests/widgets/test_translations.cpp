// The Czech translation is complete: re-scanning the sources finds no string
// that lacks a finished translation, and the embedded catalogue loads.
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

namespace {
const QString kTsFile = QStringLiteral(LOCO_SOURCE_DIR "/translations/locostudio_cs.ts");

int count(const QString &text, const QString &needle)
{
    return static_cast<int>(text.count(needle));
}
} // namespace

class TestTranslations : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void committedFileHasNoUnfinishedMessage()
    {
        QFile file(kTsFile);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString ts = QString::fromUtf8(file.readAll());
        QVERIFY(count(ts, QStringLiteral("<message")) > 20);
        QCOMPARE(count(ts, QStringLiteral("type=\"unfinished\"")), 0);
        QCOMPARE(count(ts, QStringLiteral("type=\"vanished\"")), 0);
        QCOMPARE(count(ts, QStringLiteral("<translation></translation>")), 0);
    }

    void sourcesHaveNoUntranslatedString()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString copy = dir.filePath(QStringLiteral("check_cs.ts"));
        QVERIFY(QFile::copy(kTsFile, copy));
        QProcess lupdate;
        lupdate.setProcessChannelMode(QProcess::MergedChannels);
        lupdate.start(QStringLiteral(LOCO_LUPDATE),
                      {QStringLiteral("-no-obsolete"), QStringLiteral("-locations"), QStringLiteral("none"),
                       QStringLiteral(LOCO_SOURCE_DIR "/app/studio"), QStringLiteral(LOCO_SOURCE_DIR "/widgets"),
                       QStringLiteral(LOCO_SOURCE_DIR "/core"), // OptimizationRequest's messages are the studio's too
                       QStringLiteral("-ts"), copy});
        QVERIFY(lupdate.waitForFinished(60000));
        QCOMPARE(lupdate.exitCode(), 0);
        QFile file(copy);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString ts = QString::fromUtf8(file.readAll());
        static const QRegularExpression unfinished(
            QStringLiteral("<source>([^<]*)</source>\\s*<translation type=\"unfinished\""));
        QStringList missing;
        for (auto it = unfinished.globalMatch(ts); it.hasNext();)
            missing << it.next().captured(1);
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("untranslated: ") + missing.join(QStringLiteral(" | "))));
    }

    void embeddedCatalogueTranslates()
    {
        QTranslator translator;
        QVERIFY(translator.load(QStringLiteral(":/i18n/locostudio_cs")));
        QCOMPARE(translator.translate("loco::MainWindow", "&File"), QStringLiteral("&Soubor"));
        QCOMPARE(translator.translate("loco::MainWindow", "Modules: %1 · hash %2"),
                 QStringLiteral("Moduly: %1 · hash %2"));
    }
};

QTEST_GUILESS_MAIN(TestTranslations)
#include "test_translations.moc"
