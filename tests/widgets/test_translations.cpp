// SPDX-License-Identifier: GPL-3.0-or-later
// The Czech translation is complete: re-scanning the sources finds no string
// that lacks a finished translation, and the embedded catalogue loads.
// English, the source language, has the plural forms of every count
// ("%n module(s)": "1 module", "2 modules").
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

#include "languageswitcher.h"

namespace {
const QString kTsFile = QStringLiteral(LOCO_SOURCE_DIR "/translations/locostudio_cs.ts");
const QString kEnglishTsFile = QStringLiteral(LOCO_SOURCE_DIR "/translations/locostudio_en.ts");

// lupdate over every folder with tr() (`options` first) into a copy of `ts`;
// the copy's text, or empty when lupdate failed.
QString rescanned(const QString &ts, const QStringList &options, const QTemporaryDir &dir)
{
    const QString copy = dir.filePath(QFileInfo(ts).fileName());
    QFile::remove(copy);
    if (!QFile::copy(ts, copy))
        return {};
    QProcess lupdate;
    lupdate.setProcessChannelMode(QProcess::MergedChannels);
    lupdate.start(QStringLiteral(LOCO_LUPDATE),
                  options + QStringList{QStringLiteral("-no-obsolete"), QStringLiteral("-locations"), QStringLiteral("none"),
                                        QStringLiteral(LOCO_SOURCE_DIR "/core"), QStringLiteral(LOCO_SOURCE_DIR "/app/studio"),
                                        QStringLiteral(LOCO_SOURCE_DIR "/widgets"), QStringLiteral("-ts"), copy});
    if (!lupdate.waitForFinished(60000) || lupdate.exitCode() != 0)
        return {};
    QFile file(copy);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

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

    // Every "%n" string has its English singular and plural, and English
    // installs them: "Valid robot: 1 module", never "1 modules" or "1 module(s)".
    void englishHasThePluralOfEveryCount()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString ts = rescanned(kEnglishTsFile, {QStringLiteral("-pluralonly")}, dir);
        QVERIFY(!ts.isEmpty());
        QVERIFY(count(ts, QStringLiteral("numerus=\"yes\"")) >= 15);
        static const QRegularExpression unfinished(
            QStringLiteral("<source>([^<]*)</source>\\s*<translation type=\"unfinished\""));
        QStringList missing;
        for (auto it = unfinished.globalMatch(ts); it.hasNext();)
            missing << it.next().captured(1);
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("no English plural: ") + missing.join(QStringLiteral(" | "))));

        loco::LanguageSwitcher languages;
        QVERIFY(languages.setLanguage(QStringLiteral("en")));
        const char *valid = "Valid robot: %n module(s) in %1\u00d7%2 cells.";
        QCOMPARE(QCoreApplication::translate("loco::OrganismEditor", valid, nullptr, 1).arg(1).arg(1),
                 QStringLiteral("Valid robot: 1 module in 1\u00d71 cells."));
        QCOMPARE(QCoreApplication::translate("loco::OrganismEditor", valid, nullptr, 5).arg(1).arg(5),
                 QStringLiteral("Valid robot: 5 modules in 1\u00d75 cells."));
        // Czech has three forms.
        QVERIFY(languages.setLanguage(QStringLiteral("cs")));
        QCOMPARE(QCoreApplication::translate("loco::OrganismEditor", valid, nullptr, 1).arg(1).arg(1),
                 QStringLiteral("Platný robot: 1 modul na ploše 1\u00d71 buněk."));
        QCOMPARE(QCoreApplication::translate("loco::OrganismEditor", valid, nullptr, 3).arg(1).arg(3),
                 QStringLiteral("Platný robot: 3 moduly na ploše 1\u00d73 buněk."));
        QCOMPARE(QCoreApplication::translate("loco::OrganismEditor", valid, nullptr, 5).arg(1).arg(5),
                 QStringLiteral("Platný robot: 5 modulů na ploše 1\u00d75 buněk."));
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
