// SPDX-License-Identifier: GPL-3.0-or-later
// The user guide (Help ▸ LocoStudio User Guide) names the studio's buttons,
// menus and docks exactly as the window shows them, in English and Czech;
// and the module numbers of the 3D view behave as the guide says (View ▸
// Module Numbers, N, kept as a view preference).
#include "languageswitcher.h"
#include "mainwindow.h"
#include "userguide.h"

#include "document/studiodocument.h"
#include "editor/modulepainter.h"
#include "editor/organismeditor.h"
#include "view3d/simview.h"

#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>
#include <set>

using namespace loco;

namespace {

QString robot(const char *name)
{
    return QStringLiteral(LOCO_SOURCE_DIR "/robots/") + QLatin1String(name);
}

// A name as the user reads it: without its mnemonic '&' and a label's colon.
QString shown(QString text)
{
    text.replace(QLatin1String("&&"), QLatin1String("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QLatin1Char('\x01'), QLatin1Char('&'));
    text = text.trimmed();
    if (text.endsWith(QLatin1Char(':')))
        text.chop(1);
    return text;
}

// Every name on the window: actions, menus, buttons, group boxes, labels,
// tabs and dock titles, and the 3D view's module menu (made on demand).
std::set<QString> namesOn(MainWindow &window)
{
    std::set<QString> names;
    const auto add = [&](const QString &text) {
        if (!shown(text).isEmpty())
            names.insert(shown(text));
    };
    std::unique_ptr<QMenu> moduleMenu(window.simView()->createModuleMenu(1, &window));
    for (const QAction *a : window.findChildren<QAction *>())
        add(a->text());
    for (const QMenu *m : window.findChildren<QMenu *>())
        add(m->title());
    for (const QAbstractButton *b : window.findChildren<QAbstractButton *>())
        add(b->text());
    for (const QGroupBox *g : window.findChildren<QGroupBox *>())
        add(g->title());
    for (const QLabel *l : window.findChildren<QLabel *>())
        add(l->text());
    for (const QDockWidget *d : window.findChildren<QDockWidget *>())
        add(d->windowTitle());
    for (const QTabBar *t : window.findChildren<QTabBar *>())
        for (int i = 0; i < t->count(); ++i)
            add(t->tabText(i));
    return names;
}

// The guide's names of things on the screen: its bold spans, a menu path
// (File ▸ Open…) being one name per step.
QStringList namesInGuide(const QString &markdown)
{
    static const QRegularExpression bold(QStringLiteral("\\*\\*([^*]+)\\*\\*"));
    QStringList names;
    for (auto it = bold.globalMatch(markdown); it.hasNext();)
        for (const QString &step : it.next().captured(1).split(QStringLiteral(" \u25b8 ")))
            names << step.simplified(); // a name may wrap onto the next line
    return names;
}

} // namespace

class TestUserGuide : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_settings = std::make_unique<QSettings>(m_dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        m_settings->clear();
    }
    void cleanup() { m_settings.reset(); }

    // Issue 12: the guide's button names are the buttons' names.
    void everyNameInTheGuideIsOnTheWindow_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("Czech") << QStringLiteral("cs");
    }
    void everyNameInTheGuideIsOnTheWindow()
    {
        QFETCH(QString, language);
        LanguageSwitcher languages;
        QVERIFY(languages.setLanguage(language));
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake5.grid")));
        const std::set<QString> names = namesOn(window);
        const QString guide = UserGuide::guideText(language);
        QVERIFY(!guide.isEmpty());
        const QStringList mentioned = namesInGuide(guide);
        QVERIFY2(mentioned.size() >= 30, qPrintable(QString::number(mentioned.size())));
        QStringList unknown;
        for (const QString &name : mentioned)
            if (!names.count(name))
                unknown << name;
        QStringList all(names.begin(), names.end());
        QVERIFY2(unknown.isEmpty(), qPrintable(QStringLiteral("not on the window: ") + unknown.join(QStringLiteral(" | "))
                                               + QStringLiteral("\n\nthe window has: ") + all.join(QStringLiteral(" | "))));
        // The sections the issue asked for.
        for (const char *section : {"Pair…", "Checkpoint file"})
            if (language == QLatin1String("en"))
                QVERIFY2(mentioned.contains(QString::fromUtf8(section)), section);
    }

    // Issue 10: numbers on the cubes, View ▸ Module Numbers and N toggle
    // them, the choice is the user's (settings), not the project's.
    void moduleNumbersAreAViewPreference()
    {
        {
            LanguageSwitcher languages;
            MainWindow window(*m_settings, languages);
            QVERIFY(window.openFile(robot("snake5.grid")));
            QAction *numbers = window.simView()->numbersAction();
            QVERIFY(window.simView()->showsModuleNumbers()); // on for a new user
            QMenu *view = nullptr;
            for (QAction *menu : window.menuBar()->actions())
                if (shown(menu->text()) == QLatin1String("View"))
                    view = menu->menu();
            QVERIFY(view);
            QVERIFY(view->actions().contains(numbers));
            QCOMPARE(shown(numbers->text()), QStringLiteral("Module Numbers"));
            QCOMPARE(numbers->shortcut(), QKeySequence(Qt::Key_N));
            numbers->trigger();
            QVERIFY(!window.simView()->showsModuleNumbers());
            QVERIFY(window.document()->undoStack()->isClean()); // not an edit of the project
        }
        LanguageSwitcher languages;
        MainWindow again(*m_settings, languages);
        QVERIFY(!again.simView()->showsModuleNumbers());
        again.simView()->numbersAction()->trigger();
        MainWindow third(*m_settings, languages);
        QVERIFY(third.simView()->showsModuleNumbers());
    }

    // Issue 10: the editor's numbers are readable at the size the studio
    // gives the Organism dock (kMinNumberPixels is the least ever drawn).
    void editorNumbersAreReadableInTheDock()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(robot("snake5.grid")));
        QTest::qWait(50);
        QVERIFY2(window.editor()->numberPixelSize() >= 16, qPrintable(QString::number(window.editor()->numberPixelSize())));
    }

private:
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
};

QTEST_MAIN(TestUserGuide)
#include "test_userguide.moc"
