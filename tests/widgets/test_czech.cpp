// SPDX-License-Identifier: GPL-3.0-or-later
// Texts that stayed English in a Czech studio: the shipped robots'
// descriptions in the shape library (they come from the robot files), the
// Hardware dock's first status line, and Qt's own What's This? action, after
// a live switch from English.
#include "languageswitcher.h"
#include "mainwindow.h"

#include "document/griddraft.h"
#include "editor/robotdescriptions.h"
#include "editor/shapelibrary.h"
#include "hardware/hardwarepanel.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace loco;

namespace {

const QString kRobots = QStringLiteral(LOCO_SOURCE_DIR "/robots");

QStringList shippedFiles()
{
    return QDir(kRobots).entryList({QStringLiteral("*.grid")}, QDir::Files, QDir::Name);
}

} // namespace

class TestCzech : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    // Each robot in robots/ has its description in the table, word for word
    // as its header says it (a changed description must change the table
    // and its translation), and the table has no robot that is not shipped.
    void everyShippedRobotsDescriptionIsInTheTable()
    {
        QCOMPARE(RobotDescriptions::shippedFiles(), shippedFiles());
        for (const QString &file : shippedFiles()) {
            const GridDraft draft = readGridDraft(QDir(kRobots).filePath(file));
            QVERIFY2(!draft.description.isEmpty(), qPrintable(file));
            QCOMPARE(RobotDescriptions::english(file), draft.description);
        }
        // Another robot, or an edited description, keeps its own words.
        QCOMPARE(RobotDescriptions::translated(QStringLiteral("mine.grid"), QStringLiteral("My robot.")),
                 QStringLiteral("My robot."));
        QCOMPARE(RobotDescriptions::translated(QStringLiteral("snake5.grid"), QStringLiteral("Edited.")),
                 QStringLiteral("Edited."));
    }

    void aSwitchToCzechTranslatesWhatStayedEnglish()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        LanguageSwitcher languages;
        MainWindow window(settings, languages);
        auto *library = window.findChild<ShapeLibrary *>();
        QVERIFY(library);
        QCOMPARE(library->count(), shippedFiles().size());
        auto *whatsThis = window.findChild<QAction *>(QStringLiteral("whatsThisAction"));
        QVERIFY(whatsThis);
        QCOMPARE(window.hardwarePanel()->statusText(), QStringLiteral("Not connected."));
        QCOMPARE(whatsThis->text(), QStringLiteral("What's This?"));
        QStringList english;
        for (int i = 0; i < library->count(); ++i)
            english << library->item(i)->text();
        QVERIFY2(english.join(QLatin1Char('|')).contains(QLatin1String("Five modules in a row")), qPrintable(english.join(QLatin1Char('|'))));

        QVERIFY(languages.setLanguage(QStringLiteral("cs")));
        QTRY_COMPARE(window.hardwarePanel()->statusText(), QStringLiteral("Nepřipojeno."));
        QCOMPARE(whatsThis->text(), QStringLiteral("Co je toto?")); // Qt's own catalogue, qtbase_cs.qm
        for (int i = 0; i < library->count(); ++i) {
            const QListWidgetItem *item = library->item(i);
            const QString file = QFileInfo(item->data(ShapeLibrary::PathRole).toString()).fileName();
            const QString description = item->text().section(QLatin1Char('\n'), 1);
            QVERIFY2(!description.isEmpty(), qPrintable(file));
            QVERIFY2(description != RobotDescriptions::english(file), qPrintable(file + QStringLiteral(": ") + description));
            QVERIFY2(description == item->data(Qt::AccessibleDescriptionRole).toString(), qPrintable(file));
        }
        QVERIFY(languages.setLanguage(QStringLiteral("en")));
        QTRY_COMPARE(window.hardwarePanel()->statusText(), QStringLiteral("Not connected."));
        QCOMPARE(library->item(0)->text(), english.front());
    }
};

QTEST_MAIN(TestCzech)
#include "test_czech.moc"
