// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 24, item 8: the toolbar reflowed whenever the Undo text changed
// (Play moved from x = 395 to 563). The toolbar's Undo and Redo keep their
// short names and the tooltip names the step; the Edit menu keeps the full
// "Undo …" text; no toolbar button moves as the texts change.
#include "document/gaitcommands.h"
#include "document/studiodocument.h"
#include "languageswitcher.h"
#include "mainwindow.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"

#include <QAction>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <map>

using namespace loco;

class TestStudioToolbar : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void toolbarButtonsStayPutAsTheUndoTextChanges()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        LanguageSwitcher languages;
        MainWindow window(settings, languages);
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(QStringLiteral(LOCO_SOURCE_DIR "/robots/snake5.grid")));

        auto *toolbar = window.findChild<QToolBar *>(QStringLiteral("MainToolbar"));
        auto *play = window.findChild<QAction *>(QStringLiteral("playAction"));
        auto *undo = window.findChild<QAction *>(QStringLiteral("undoAction"));
        auto *redo = window.findChild<QAction *>(QStringLiteral("redoAction"));
        QVERIFY(toolbar && play && undo && redo);
        QUndoStack *stack = window.document()->undoStack();
        const auto places = [&] {
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest); // as the next paint would
            std::map<QAction *, QRect> where;
            for (QAction *a : toolbar->actions())
                if (QWidget *w = toolbar->widgetForAction(a))
                    where[a] = w->geometry();
            return where;
        };
        const auto before = places();
        QVERIFY(before.contains(play));
        qInfo("Play at x = %d; the toolbar shows %s", before.at(play).x(),
              undo->icon().isNull() ? "texts (no icon theme)" : "icons");

        // Edits whose names differ in length: a setting, a gait with a long name, undo and redo.
        auto *seed = window.optimizerPanel()->findChild<QSpinBox *>(QStringLiteral("seedSpin"));
        QVERIFY(seed);
        seed->setValue(7);
        QVERIFY(stack->canUndo());
        QVERIFY2(undo->text().contains(stack->undoText()), qPrintable(undo->text())); // the Edit menu names it
        QCOMPARE(places(), before);
        const auto wave = window.document()->builtInWave();
        QVERIFY(wave);
        NamedGait gait{QStringLiteral("a gait with a name long enough to push every button after it aside"), wave->gait};
        stack->push(new AddGaitCommand(window.document(), gait, [name = gait.name] { return QStringLiteral("Add “%1”").arg(name); }));
        QVERIFY2(undo->text().contains(gait.name), qPrintable(undo->text()));
        QVERIFY2(undo->toolTip().contains(gait.name), qPrintable(undo->toolTip())); // and so does the tooltip
        QCOMPARE(places(), before);
        stack->undo();
        QVERIFY2(redo->text().contains(gait.name), qPrintable(redo->text()));
        QCOMPARE(places(), before);
        stack->undo();
        QVERIFY(!stack->canUndo());
        QCOMPARE(places(), before);

        // The toolbar's own entries keep their short names.
        auto *undoButton = qobject_cast<QToolButton *>(toolbar->widgetForAction(undo));
        QVERIFY(undoButton);
        QCOMPARE(undoButton->text(), QStringLiteral("Undo"));
    }
};

QTEST_MAIN(TestStudioToolbar)
#include "test_studiotoolbar.moc"
