// SPDX-License-Identifier: GPL-3.0-or-later
// The organism editor driven offscreen with simulated mouse and keys: edits
// through the undo stack, drags as one step, validation marks, limits, the
// failure request, lenient loading of broken files, writing drafts, and the
// shape library.
#include "document/griddraft.h"
#include "editor/organismeditor.h"
#include "editor/modulepainter.h"
#include "editor/orientationpalette.h"
#include "editor/shapelibrary.h"
#include "document/studiodocument.h"
#include "document/wavegait.h"

#include "organism/gridfile.h"
#include "organism/gridwriter.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLayout>
#include <QMouseEvent>
#include <QRandomGenerator>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <algorithm>
#include <climits>
#include <memory>
#include <tuple>

using namespace loco;

namespace {

QString robot(const char *name)
{
    return QStringLiteral(LOCO_SOURCE_DIR "/robots/") + QLatin1String(name);
}

Orientation o(char c)
{
    return *orientationFromChar(c);
}

// The cells as rows of characters ('.' empty, trailing empties cut), e.g.
// ">>>\n.^" — short to write in expectations. Also checks that the cells
// sit at the top-left corner like the Organism built from them.
QString shape(const StudioDocument &doc)
{
    const GridCells &cells = doc.cells();
    if (cells.empty())
        return {};
    int top = INT_MAX, left = INT_MAX, bottom = INT_MIN, right = INT_MIN;
    for (const auto &[c, or_] : cells) {
        top = std::min(top, c.row);
        bottom = std::max(bottom, c.row);
        left = std::min(left, c.col);
        right = std::max(right, c.col);
    }
    QStringList rows;
    for (int r = top; r <= bottom; ++r) {
        QString line(right - left + 1, QLatin1Char('.'));
        for (const auto &[c, or_] : cells)
            if (c.row == r)
                line[c.col - left] = QLatin1Char(orientationChar(or_));
        while (line.endsWith(QLatin1Char('.')))
            line.chop(1);
        rows << line;
    }
    QString text = rows.join(QLatin1Char('\n'));
    if (top != 0 || left != 0)
        text.prepend(QStringLiteral("(not at 0,0) "));
    return text;
}

GridCells cellsFrom(const QString &rows)
{
    GridCells cells;
    const QStringList lines = rows.split(QLatin1Char('\n'));
    for (int r = 0; r < lines.size(); ++r)
        for (int c = 0; c < lines[r].size(); ++c)
            if (auto orientation = orientationFromChar(lines[r][c].toLatin1()))
                cells[{r, c}] = *orientation;
    return cells;
}

void sendMouse(QWidget &w, QEvent::Type type, QPoint pos, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QMouseEvent event(type, QPointF(pos), QPointF(w.mapToGlobal(pos)), button, buttons, mods);
    QApplication::sendEvent(&w, &event);
}

void hover(QWidget &w, QPoint pos)
{
    sendMouse(w, QEvent::MouseMove, pos, Qt::NoButton, Qt::NoButton);
}

// A drag through the given points, pressed with `button` at the first one.
void drag(QWidget &w, const QList<QPoint> &points, Qt::MouseButton button = Qt::LeftButton)
{
    QTest::mousePress(&w, button, Qt::NoModifier, points.front());
    for (qsizetype i = 1; i < points.size(); ++i)
        sendMouse(w, QEvent::MouseMove, points[i], Qt::NoButton, button);
    QTest::mouseRelease(&w, button, Qt::NoModifier, points.back());
}

// The editor's message lines, by the names a screen reader says.
QLabel *labelNamed(const QWidget &editor, const QString &accessibleName)
{
    for (QLabel *label : editor.findChildren<QLabel *>())
        if (label->accessibleName() == accessibleName)
            return label;
    return nullptr;
}

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

// A document with an editor on screen.
struct Studio
{
    StudioDocument doc;
    std::unique_ptr<OrganismEditor> editor;

    explicit Studio(QSize size = QSize(640, 560))
    {
        editor = std::make_unique<OrganismEditor>(&doc);
        editor->resize(size);
        editor->show();
    }
    bool exposed() { return QTest::qWaitForWindowExposed(editor.get()); }
    void click(int row, int col, Qt::MouseButton button = Qt::LeftButton, Qt::KeyboardModifiers mods = {})
    {
        QTest::mouseClick(editor.get(), button, mods, editor->cellCenter(row, col));
    }
    void key(int key, Qt::KeyboardModifiers mods = {}) { QTest::keyClick(editor.get(), Qt::Key(key), mods); }
    int steps() { return doc.undoStack()->count(); }
};

} // namespace

class TestOrganismEditor : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void placeRemoveRotate()
    {
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(s.doc.cells().empty());
        s.editor->setBrush(o('>'));
        s.click(0, 0);
        QCOMPARE(shape(s.doc), QStringLiteral(">"));
        s.click(0, 1);
        QCOMPARE(shape(s.doc), QStringLiteral(">>"));
        // The margin to the left grows the robot; cells stay at the corner.
        s.click(0, -1);
        QCOMPARE(shape(s.doc), QStringLiteral(">>>"));
        QCOMPARE(s.steps(), 3);
        QVERIFY(s.doc.organism());
        QCOMPARE(s.doc.organism()->moduleCount(), 3);

        s.key(Qt::Key_2); // pitch, head north
        QCOMPARE(s.editor->brush(), std::optional(o('^')));
        s.click(1, 1);
        QCOMPARE(shape(s.doc), QStringLiteral(">>>\n.^"));
        // Clicking the same orientation again changes nothing.
        s.click(1, 1);
        QCOMPARE(s.steps(), 4);

        // R turns the module under the cursor counter-clockwise, Shift+R
        // swaps pitch and yaw keeping the head.
        hover(*s.editor, s.editor->cellCenter(0, 0));
        QCOMPARE(s.editor->currentCell(), std::optional(GridCell{0, 0}));
        s.key(Qt::Key_R);
        QCOMPARE(shape(s.doc), QStringLiteral("^>>\n.^"));
        s.key(Qt::Key_R);
        QCOMPARE(shape(s.doc), QStringLiteral("<>>\n.^"));
        s.key(Qt::Key_R, Qt::ShiftModifier);
        QCOMPARE(shape(s.doc), QStringLiteral("W>>\n.^"));
        s.key(Qt::Key_R, Qt::ShiftModifier);
        QCOMPARE(shape(s.doc), QStringLiteral("<>>\n.^"));

        // A different brush replaces a module's orientation.
        s.key(Qt::Key_5);
        s.click(0, 2);
        QCOMPARE(shape(s.doc), QStringLiteral("<>E\n.^"));

        // Right click removes with any brush, so does the eraser (key 0).
        s.click(0, 2, Qt::RightButton);
        QCOMPARE(shape(s.doc), QStringLiteral("<>\n.^"));
        s.key(Qt::Key_0);
        QCOMPARE(s.editor->brush(), std::nullopt);
        s.click(1, 1);
        QCOMPARE(shape(s.doc), QStringLiteral("<>"));
        // Delete removes the module under the cursor; the rest moves to the corner.
        hover(*s.editor, s.editor->cellCenter(0, 0));
        s.key(Qt::Key_Delete);
        QCOMPARE(shape(s.doc), QStringLiteral(">"));
        // Nothing to erase: no undo step.
        const int before = s.steps();
        s.click(0, 3, Qt::RightButton);
        QCOMPARE(s.steps(), before);
    }

    void keyboardOnlyEditing()
    {
        Studio s;
        QVERIFY(s.exposed());
        s.editor->setFocus();
        s.key(Qt::Key_3); // '<'
        s.key(Qt::Key_Space); // puts the cursor in the middle first
        s.key(Qt::Key_Space);
        QCOMPARE(shape(s.doc), QStringLiteral("<"));
        s.key(Qt::Key_Right);
        s.key(Qt::Key_8); // 'S'
        s.key(Qt::Key_Return);
        QCOMPARE(shape(s.doc), QStringLiteral("<S"));
        // Over an empty cell R turns the brush instead.
        s.key(Qt::Key_Down);
        s.key(Qt::Key_R);
        QCOMPARE(s.editor->brush(), std::optional(o('E')));
        QCOMPARE(s.editor->orientationPalette()->brush(), std::optional(o('E')));
    }

    void undoRedoRestoresExactly()
    {
        Studio s;
        QVERIFY(s.exposed());
        const GridParseResult cross = loadGridFile(robot("cross.grid").toStdString());
        QVERIFY(cross.ok());
        s.doc.setOrganism(cross.organism);
        std::vector<GridCells> states{s.doc.cells()};
        s.editor->setBrush(o('v'));
        s.click(3, 1); // below the bottom arm
        states.push_back(s.doc.cells());
        s.click(0, 1, Qt::RightButton);
        states.push_back(s.doc.cells());
        s.click(1, -1); // left margin: everything shifts one column
        states.push_back(s.doc.cells());
        hover(*s.editor, s.editor->cellCenter(1, 2));
        s.key(Qt::Key_R, Qt::ShiftModifier);
        states.push_back(s.doc.cells());
        QCOMPARE(s.steps(), 4);
        QCOMPARE(shape(s.doc), QStringLiteral(".>>>\nv.S\n..v"));

        QUndoStack *undo = s.doc.undoStack();
        for (int i = static_cast<int>(states.size()) - 2; i >= 0; --i) {
            undo->undo();
            QVERIFY(s.doc.cells() == states[static_cast<std::size_t>(i)]);
        }
        QCOMPARE(s.doc.organism()->contentHash(), cross.organism.contentHash());
        QCOMPARE(s.doc.name(), QStringLiteral("cross"));
        for (std::size_t i = 1; i < states.size(); ++i) {
            undo->redo();
            QVERIFY(s.doc.cells() == states[i]);
        }
    }

    void dirtyFlagFollowsUndoStack()
    {
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("snake3.grid"), nullptr));
        QUndoStack *undo = s.doc.undoStack();
        QVERIFY(undo->isClean());
        QSignalSpy clean(undo, &QUndoStack::cleanChanged);
        s.editor->setBrush(o('>'));
        s.click(0, 3);
        QVERIFY(!undo->isClean());
        undo->undo();
        QVERIFY(undo->isClean());
        undo->redo();
        QVERIFY(!undo->isClean());
        undo->setClean(); // what saving does
        s.click(0, 3, Qt::RightButton);
        QVERIFY(!undo->isClean());
        undo->undo();
        QVERIFY(undo->isClean());
        QCOMPARE(clean.count(), 6);
    }

    void dragIsOneUndoStep()
    {
        Studio s;
        QVERIFY(s.exposed());
        s.editor->setBrush(o('>'));
        // The last move jumps two rows: the cell in between is painted too.
        drag(*s.editor, {s.editor->cellCenter(0, 0), s.editor->cellCenter(0, 1), s.editor->cellCenter(0, 3),
                         s.editor->cellCenter(2, 3)});
        QCOMPARE(shape(s.doc), QStringLiteral(">>>>\n...>\n...>"));
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.doc.undoStack()->text(0), QStringLiteral("Draw modules"));
        s.doc.undoStack()->undo();
        QVERIFY(s.doc.cells().empty());
        s.doc.undoStack()->redo();
        QCOMPARE(shape(s.doc), QStringLiteral(">>>>\n...>\n...>"));

        // Erasing along with the right button is one step as well.
        drag(*s.editor, {s.editor->cellCenter(2, 3), s.editor->cellCenter(0, 3), s.editor->cellCenter(0, 2)},
             Qt::RightButton);
        QCOMPARE(shape(s.doc), QStringLiteral(">>"));
        QCOMPARE(s.steps(), 2);
        QCOMPARE(s.doc.undoStack()->text(1), QStringLiteral("Erase modules"));
        s.doc.undoStack()->undo();
        QCOMPARE(shape(s.doc), QStringLiteral(">>>>\n...>\n...>"));
    }

    void dragIntoTheMarginKeepsPainting()
    {
        // Each cell placed left of the robot shifts the document's cells;
        // the drag must keep painting the cells under the mouse.
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("snake3.grid"), nullptr));
        s.editor->setBrush(o('E'));
        const QList<QPoint> path{s.editor->cellCenter(1, 0), s.editor->cellCenter(1, -1),
                                 s.editor->cellCenter(0, -1)};
        drag(*s.editor, path);
        QCOMPARE(shape(s.doc), QStringLiteral("E>>>\nEE"));
        QCOMPARE(s.steps(), 1);
        // After the drag the layout follows the new shape.
        QCOMPARE(s.editor->cellAt(s.editor->cellCenter(0, 0)), std::optional(GridCell{0, 0}));
    }

    void clicksInARowPlaceOneModuleEach()
    {
        // The user aims at fixed screen points, one cell apart: the drawing
        // must not move under the cursor between clicks, in any direction,
        // while there is room for the margin to grow into.
        for (const QPoint step : {QPoint(1, 0), QPoint(-1, 0), QPoint(0, 1), QPoint(0, -1)}) {
            Studio s(QSize(760, 900));
            QVERIFY(s.exposed());
            s.editor->setBrush(step.x() != 0 ? o('>') : o('^'));
            const QPoint start = s.editor->cellCenter(0, 0);
            const double cell = s.editor->cellCenter(0, 1).x() - start.x();
            for (int i = 0; i < 4; ++i)
                QTest::mouseClick(s.editor.get(), Qt::LeftButton, {}, start + step * (cell * i));
            QCOMPARE(s.doc.cells().size(), std::size_t(4));
            QCOMPARE(s.steps(), 4);
            // A resize lets the grid fit its cells again.
            s.editor->resize(s.editor->size() + QSize(40, 40));
            QCOMPARE(s.editor->cellAt(s.editor->cellCenter(0, 0)), std::optional(GridCell{0, 0}));
        }
    }

    void failuresFollowRenumberedModules()
    {
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("snake3.grid"), nullptr));
        s.doc.setFailures(*FailureScenario::parse("3:limp", 3)); // the last module
        QSignalSpy notes(s.editor.get(), &OrganismEditor::statusMessage);
        // A module above the first becomes #1: every other number moves on.
        s.editor->setBrush(o('^'));
        s.click(-1, 0);
        QCOMPARE(shape(s.doc), QStringLiteral("^\n>>>"));
        QCOMPARE(s.doc.failures().toString(), std::string("4:limp"));
        QVERIFY(!notes.isEmpty());
        const QString note = notes.last().at(0).toString();
        QVERIFY2(note.contains(QStringLiteral("1\u21922")) && note.contains(QStringLiteral("3\u21924")),
                 qPrintable(note));
        QVERIFY2(note.contains(QStringLiteral("Failures moved")), qPrintable(note));
        // Undo brings the numbers and the failure back.
        s.doc.undoStack()->undo();
        QCOMPARE(shape(s.doc), QStringLiteral(">>>"));
        QCOMPARE(s.doc.failures().toString(), std::string("3:limp"));
        s.doc.undoStack()->redo();
        QCOMPARE(s.doc.failures().toString(), std::string("4:limp"));
        // Removing a failed module removes its failure.
        s.editor->setBrush(std::nullopt);
        s.click(1, 2);
        QCOMPARE(shape(s.doc), QStringLiteral("^\n>>"));
        QVERIFY(s.doc.failures().isHealthy());
    }

    // Issue 8: an insert that renumbers modules, then undo. The grid keeps
    // its cell size and place, the message lines keep their height, and
    // the renumbering note describes what the undo did, not the insert.
    void layoutStaysStillThroughUndo()
    {
        Studio s(QSize(340, 560)); // about the Organism dock's default size
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("quadruped.grid"), nullptr));
        s.editor->layout()->activate();
        auto *status = labelNamed(*s.editor, QStringLiteral("Editor status"));
        auto *problems = labelNamed(*s.editor, QStringLiteral("Validation messages"));
        QVERIFY(status && problems);
        const auto still = [&] {
            s.editor->layout()->activate(); // as the event loop would after a change
            return std::tuple(s.editor->cellCenter(0, 0), s.editor->cellCenter(0, 1).x() - s.editor->cellCenter(0, 0).x(),
                              status->height(), problems->height());
        };
        const auto before = still();
        // Between the legs of the third row: module 6 becomes 7, and on.
        s.editor->setBrush(o('^'));
        s.click(2, 1);
        QCOMPARE(s.doc.cells().size(), std::size_t(17));
        QVERIFY2(s.editor->statusText().contains(QStringLiteral("6\u21927")), qPrintable(s.editor->statusText()));
        const auto inserted = still();
        QCOMPARE(inserted, before);
        s.doc.undoStack()->undo();
        QCOMPARE(s.doc.cells().size(), std::size_t(16));
        QCOMPARE(still(), inserted);
        QVERIFY2(!s.editor->statusText().contains(QStringLiteral("6\u21927")), qPrintable(s.editor->statusText()));
        QVERIFY2(s.editor->statusText().contains(QStringLiteral("7\u21926")), qPrintable(s.editor->statusText()));
        s.doc.undoStack()->redo();
        QCOMPARE(still(), inserted);
        QVERIFY2(s.editor->statusText().contains(QStringLiteral("6\u21927")), qPrintable(s.editor->statusText()));
        // An undo at the top edge moves every cell: the drawing moves with them.
        s.click(-1, 0);
        QCOMPARE(s.editor->cellAt(std::get<0>(inserted)), std::optional(GridCell{1, 0}));
        const QPoint spine = s.editor->cellCenter(4, 0);
        s.doc.undoStack()->undo();
        QCOMPARE(s.editor->cellCenter(3, 0), spine);
        QCOMPARE(still(), inserted);
    }

    // Issue 10: numbers large enough to read at the size the Organism dock
    // starts with (16 px and more; never under kMinNumberPixels), growing
    // with the zoom, and drawn dark on the pastel module colours.
    void moduleNumbersAreReadable()
    {
        Studio s(QSize(340, 560));
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("snake5.grid"), nullptr));
        s.editor->layout()->activate();
        const int pixels = s.editor->numberPixelSize();
        QVERIFY2(pixels >= 16, qPrintable(QString::number(pixels)));
        // The glyph drawn in module 3's body half is about that tall.
        const QImage picture = s.editor->grab().toImage();
        const QPoint centre = s.editor->cellCenter(0, 2);
        const int cell = s.editor->cellCenter(0, 3).x() - centre.x();
        int top = INT_MAX, bottom = INT_MIN;
        for (int y = centre.y() - cell / 2; y < centre.y() + cell / 2; ++y)
            for (int x = centre.x() - cell / 2; x < centre.x(); ++x) // snake5 heads east: the body is west
                if (QColor(picture.pixel(x, y)).lightnessF() < 0.2) {
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
        QVERIFY2(bottom - top + 1 >= pixels * 6 / 10, qPrintable(QStringLiteral("%1 px").arg(bottom - top + 1)));
        s.editor->setZoom(2);
        QVERIFY(s.editor->numberPixelSize() > pixels);
        s.editor->setZoom(kMinNumberPixels / 2.0 / pixels); // cells too small to read a number in
        QCOMPARE(s.editor->numberPixelSize(), 0);
    }

    // A gait is made for one shape: after an edit the editor says that the
    // selected gait waits for its shape, and the undo takes the note away.
    void aGaitOfTheOldShapeIsSaidToWait()
    {
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("snake3.grid"), nullptr));
        s.doc.setCurrentGait(s.doc.addGait({QStringLiteral("snake3 wave"), travellingWaveGait(*s.doc.organism())}));
        QVERIFY(!s.editor->problemsText().contains(QStringLiteral("another shape")));
        s.editor->setBrush(o('>'));
        s.click(0, 3);
        QVERIFY(!s.doc.gaitFits(0));
        QVERIFY2(s.editor->problemsText().contains(QStringLiteral("\u201csnake3 wave\u201d was made for another shape")),
                 qPrintable(s.editor->problemsText()));
        s.doc.undoStack()->undo();
        QVERIFY(s.doc.gaitFits(0));
        QVERIFY(!s.editor->problemsText().contains(QStringLiteral("another shape")));
    }

    void disconnectedIsMarked()
    {
        Studio s;
        QVERIFY(s.exposed());
        s.editor->setBrush(o('>'));
        s.click(0, 0);
        s.click(0, 1);
        s.click(0, 3);
        QVERIFY(!s.doc.organism());
        QVERIFY(!s.doc.validationErrors().empty());
        const QString error = QString::fromStdString(s.doc.validationErrors().front().message);
        QVERIFY(error.contains(QStringLiteral("disconnected parts")));
        QVERIFY(s.editor->problemsText().contains(QStringLiteral("disconnected parts")));
        QCOMPARE(s.editor->strayCells(), (std::set<GridCell>{{0, 3}}));

        // The marks are drawn: the stray module's outline is red.
        const QImage image = s.editor->grab().toImage();
        const int half = (s.editor->cellCenter(0, 1).x() - s.editor->cellCenter(0, 0).x()) / 2;
        auto redAlongTop = [&](int row, int col) {
            const QPoint centre = s.editor->cellCenter(row, col);
            int red = 0;
            for (int y = centre.y() - half; y < centre.y() - half + std::max(4, half / 4); ++y)
                for (int x = centre.x() - half; x < centre.x() + half; ++x) {
                    const QColor c = image.pixelColor(x, y);
                    red += c.red() > 180 && c.green() < 60 && c.blue() < 60;
                }
            return red;
        };
        QVERIFY2(redAlongTop(0, 3) > half, qPrintable(QString::number(redAlongTop(0, 3))));
        QVERIFY(redAlongTop(0, 0) < half / 4);

        // Bridging the gap makes it one valid robot again.
        s.click(0, 2);
        QVERIFY(s.doc.organism());
        QVERIFY(s.editor->strayCells().empty());
        QVERIFY(s.editor->problemsText().contains(QStringLiteral("Valid")));
    }

    void limitsAreEnforced()
    {
        Studio s(QSize(900, 900));
        QVERIFY(s.exposed());
        QString block;
        for (int r = 0; r < 8; ++r)
            block += QStringLiteral(">>>>>>>>\n");
        s.doc.setGrid(cellsFrom(block.trimmed()), QStringLiteral("block"), QString());
        QVERIFY(s.doc.organism());
        QCOMPARE(s.doc.organism()->moduleCount(), 64);
        QSignalSpy status(s.editor.get(), &OrganismEditor::statusMessage);
        s.editor->setBrush(o('>'));
        s.click(0, 8);
        QCOMPARE(s.doc.cells().size(), std::size_t(64));
        QCOMPARE(s.steps(), 0);
        QCOMPARE(status.count(), 1);
        QVERIFY(s.editor->statusText().contains(QStringLiteral("64")));
        // Changing a module's orientation is fine at the limit.
        s.editor->setBrush(o('^'));
        s.click(3, 3);
        QCOMPARE(s.doc.cells().at({3, 3}), o('^'));

        // A row of 31, then the 32nd column is accepted, a 33rd refused.
        s.doc.undoStack()->clear();
        s.doc.setGrid(cellsFrom(QString(31, QLatin1Char('>'))), QStringLiteral("row"), QString());
        s.editor->setBrush(o('>'));
        s.click(0, 31);
        QCOMPARE(s.doc.cells().size(), std::size_t(32));
        QVERIFY(s.doc.organism());
        QCOMPARE(s.doc.organism()->columns(), 32);
        s.click(0, 32);
        s.click(0, -1);
        QCOMPARE(s.doc.cells().size(), std::size_t(32));
        QVERIFY(s.editor->statusText().contains(QStringLiteral("32")));
        s.click(1, 0);
        QCOMPARE(s.doc.cells().size(), std::size_t(33));
        QVERIFY(s.editor->statusText().isEmpty()); // a successful edit clears the refusal
    }

    void ctrlClickRequestsFailureToggle()
    {
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("cross.grid"), nullptr));
        QSignalSpy toggled(s.editor.get(), &OrganismEditor::moduleFailureToggleRequested);
        s.click(1, 2, Qt::LeftButton, Qt::ControlModifier);
        s.click(2, 1, Qt::LeftButton, Qt::ControlModifier);
        s.click(0, 0, Qt::LeftButton, Qt::ControlModifier); // empty: nothing to toggle
        QCOMPARE(toggled.count(), 2);
        QCOMPARE(toggled.at(0).at(0).toInt(), 4);
        QCOMPARE(toggled.at(1).at(0).toInt(), 5);
        QCOMPARE(s.steps(), 0);
        QCOMPARE(shape(s.doc), QStringLiteral(".^\n>>>\n.v"));
    }

    void zoomWithCtrlWheel()
    {
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(loadGridIntoDocument(s.doc, robot("snake5.grid"), nullptr));
        const int before = s.editor->cellCenter(0, 1).x() - s.editor->cellCenter(0, 0).x();
        const QPointF at = s.editor->cellCenter(0, 2);
        QWheelEvent wheel(at, s.editor->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                          Qt::ControlModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(s.editor.get(), &wheel);
        QVERIFY(s.editor->zoom() > 1.0);
        const int after = s.editor->cellCenter(0, 1).x() - s.editor->cellCenter(0, 0).x();
        QVERIFY2(after > before, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
        // The cell under the mouse stays under it.
        QCOMPARE(s.editor->cellAt(at), std::optional(GridCell{0, 2}));
        s.key(Qt::Key_0, Qt::ControlModifier);
        QCOMPARE(s.editor->zoom(), 1.0);
        QCOMPARE(s.editor->cellCenter(0, 1).x() - s.editor->cellCenter(0, 0).x(), before);
    }

    void invalidFileLoadsAsDraft()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("typo.grid"));
        QVERIFY(writeFile(path, "name: typo\ndescription: a snake with a typo\n\n>>x>>\n"));
        StudioDocument doc;
        QString message;
        QVERIFY(loadGridIntoDocument(doc, path, &message));
        QVERIFY2(message.contains(QStringLiteral("unknown character 'x'")), qPrintable(message));
        QCOMPARE(shape(doc), QStringLiteral(">>.>>"));
        QCOMPARE(doc.name(), QStringLiteral("typo"));
        QCOMPARE(doc.description(), QStringLiteral("a snake with a typo"));
        QCOMPARE(doc.fileName(), path);
        QVERIFY(!doc.organism());
        const QString error = QString::fromStdString(doc.validationErrors().front().message);
        QVERIFY(error.contains(QStringLiteral("disconnected parts")));
        QVERIFY(doc.undoStack()->isClean());

        // In the editor the file's problem is marked at its cell until an edit.
        Studio s;
        QVERIFY(s.exposed());
        QVERIFY(s.editor->openFile(path, &message));
        QVERIFY(message.contains(QStringLiteral("line 4, column 3")));
        QCOMPARE(s.editor->fileProblemCells(), (std::vector<GridCell>{{0, 2}}));
        QVERIFY(s.editor->problemsText().contains(QStringLiteral("unknown character")));
        QCOMPARE(s.editor->strayCells(), (std::set<GridCell>{{0, 3}, {0, 4}}));
        s.editor->setBrush(o('>'));
        s.click(0, 2);
        QVERIFY(s.doc.organism());
        QVERIFY(s.editor->fileProblemCells().empty());
        QVERIFY(!s.editor->problemsText().contains(QStringLiteral("unknown character")));

        // A header problem alone still gives the whole robot.
        QVERIFY(writeFile(path, "colour: red\n^^^\n"));
        QVERIFY(loadGridIntoDocument(doc, path, &message));
        QVERIFY(message.contains(QStringLiteral("malformed header")));
        QCOMPARE(shape(doc), QStringLiteral("^^^"));
        QVERIFY(doc.organism());

        // So many typos that the strict parser gives up: still read leniently.
        QByteArray many;
        for (int r = 0; r < 30; ++r)
            many += ">x>>x>>\n";
        QVERIFY(writeFile(path, many));
        QVERIFY(loadGridIntoDocument(doc, path, &message));
        QCOMPARE(doc.cells().size(), std::size_t(64)); // the module limit holds for drafts
        QVERIFY(message.contains(QStringLiteral("giving up")));
    }

    void unreadableFilesAreRefused()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        StudioDocument doc;
        QVERIFY(loadGridIntoDocument(doc, robot("snake4.grid"), nullptr));
        const GridCells kept = doc.cells();
        QString message;

        QVERIFY(!loadGridIntoDocument(doc, dir.filePath(QStringLiteral("missing.grid")), &message));
        QVERIFY(message.contains(QStringLiteral("no such file")));
        QVERIFY(!loadGridIntoDocument(doc, dir.path(), &message));
        QVERIFY(message.contains(QStringLiteral("is a directory")));

        QByteArray garbage(4096, '\0');
        QRandomGenerator random(7);
        for (char &b : garbage)
            b = static_cast<char>(random.bounded(256));
        const QString binary = dir.filePath(QStringLiteral("binary.grid"));
        QVERIFY(writeFile(binary, garbage));
        QVERIFY(!loadGridIntoDocument(doc, binary, &message));
        QVERIFY2(message.contains(QStringLiteral("not a robot grid")), qPrintable(message));

        const QString huge = dir.filePath(QStringLiteral("huge.grid"));
        QVERIFY(writeFile(huge, QByteArray(1024 * 1024 + 10, '>')));
        QVERIFY(!loadGridIntoDocument(doc, huge, &message));
        QVERIFY(message.contains(QStringLiteral("larger than")));

        QVERIFY(doc.cells() == kept);
        QCOMPARE(doc.fileName(), robot("snake4.grid"));
    }

    void gridTextRoundTripValid()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        StudioDocument doc;
        QVERIFY(loadGridIntoDocument(doc, robot("quadruped.grid"), nullptr));
        QVERIFY(doc.organism());
        const QString text = gridTextOf(doc);
        QCOMPARE(text.toStdString(), writeGrid(*doc.organism()));
        const QString path = dir.filePath(QStringLiteral("copy.grid"));
        QVERIFY(writeFile(path, text.toUtf8()));
        StudioDocument again;
        QString message;
        QVERIFY(loadGridIntoDocument(again, path, &message));
        QVERIFY(message.isEmpty());
        QVERIFY(again.organism());
        QCOMPARE(again.organism()->contentHash(), doc.organism()->contentHash());
        QCOMPARE(again.name(), doc.name());
        QCOMPARE(again.description(), doc.description());
        QVERIFY(again.cells() == doc.cells());
    }

    void gridTextRoundTripDraft()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        StudioDocument doc;
        doc.setGrid(cellsFrom(QStringLiteral(">>.N\n\nv..S")), QStringLiteral("draft"),
                    QStringLiteral("three pieces, one empty row"));
        QVERIFY(!doc.organism());
        const QString text = gridTextOf(doc);
        QVERIFY(text.contains(QStringLiteral("name: draft")));
        const QString path = dir.filePath(QStringLiteral("draft.grid"));
        QVERIFY(writeFile(path, text.toUtf8()));
        StudioDocument again;
        QString message;
        QVERIFY(loadGridIntoDocument(again, path, &message));
        QVERIFY(message.contains(QStringLiteral("disconnected parts")));
        QVERIFY(again.cells() == doc.cells());
        QCOMPARE(again.name(), QStringLiteral("draft"));
        QCOMPARE(again.description(), QStringLiteral("three pieces, one empty row"));
        QCOMPARE(gridTextOf(again), text);

        // An empty draft round-trips too.
        StudioDocument empty;
        QVERIFY(writeFile(path, gridTextOf(empty).toUtf8()));
        QVERIFY(loadGridIntoDocument(again, path, &message));
        QVERIFY(again.cells().empty());
    }

    void shapeLibraryListsShippedRobots()
    {
        ShapeLibrary library(QStringLiteral(LOCO_SOURCE_DIR "/robots"));
        QCOMPARE(library.count(), 7);
        QStringList names;
        int snake5 = -1;
        for (int i = 0; i < library.count(); ++i) {
            names << library.item(i)->data(ShapeLibrary::NameRole).toString();
            if (names.back() == QLatin1String("snake5"))
                snake5 = i;
        }
        names.sort();
        QCOMPARE(names, (QStringList{QStringLiteral("cross"), QStringLiteral("lizard"), QStringLiteral("quadruped"),
                                     QStringLiteral("s-shape"), QStringLiteral("snake3"), QStringLiteral("snake4"),
                                     QStringLiteral("snake5")}));
        QVERIFY(snake5 >= 0);
        QVERIFY(library.item(snake5)->text().startsWith(QStringLiteral("snake5\nFive modules in a row")));
        QVERIFY(!library.item(snake5)->icon().isNull());

        QSignalSpy chosen(&library, &ShapeLibrary::shapeChosen);
        library.setCurrentRow(snake5);
        QTest::keyClick(&library, Qt::Key_Return);
        QCOMPARE(chosen.count(), 1);
        QCOMPARE(QFileInfo(chosen.at(0).at(0).toString()), QFileInfo(robot("snake5.grid")));

        // A broken file is listed, marked, and can still be chosen.
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath(QStringLiteral("broken.grid")), "name: broken\n>x>\n"));
        library.setDirectory(dir.path());
        QCOMPARE(library.count(), 1);
        QVERIFY(library.item(0)->text().contains(QStringLiteral("problems")));
    }

    // Not a check: LOCO_EDITOR_SCREENSHOTS=DIR saves pictures to look at.
    void screenshots()
    {
        const QString out = qEnvironmentVariable("LOCO_EDITOR_SCREENSHOTS");
        if (out.isEmpty())
            QSKIP("set LOCO_EDITOR_SCREENSHOTS=DIR to save screenshots");
        QDir().mkpath(out);
        {
            Studio s(QSize(620, 420));
            QVERIFY(s.exposed());
            QVERIFY(s.editor->openFile(robot("snake5.grid")));
            s.editor->layout()->activate(); // the messages' height, as the event loop would
            hover(*s.editor, s.editor->cellCenter(1, 2));
            QVERIFY(s.editor->grab().save(out + QStringLiteral("/snake5.png")));
        }
        {
            QTemporaryDir dir;
            const QString path = dir.filePath(QStringLiteral("draft.grid"));
            QVERIFY(writeFile(path, "name: draft\n.^..\n>>x>E\n\n..v\n"));
            Studio s(QSize(620, 520));
            QVERIFY(s.exposed());
            QVERIFY(s.editor->openFile(path));
            s.editor->layout()->activate();
            s.editor->setBrush(o('N'));
            hover(*s.editor, s.editor->cellCenter(0, 3));
            QVERIFY(s.editor->grab().save(out + QStringLiteral("/draft.png")));
        }
        {
            Studio s(QSize(620, 640));
            QVERIFY(s.exposed());
            QVERIFY(s.editor->openFile(robot("quadruped.grid")));
            QVERIFY(s.editor->grab().save(out + QStringLiteral("/quadruped.png")));
        }
        ShapeLibrary library(QStringLiteral(LOCO_SOURCE_DIR "/robots"));
        library.resize(360, 480);
        library.show();
        QVERIFY(QTest::qWaitForWindowExposed(&library));
        QVERIFY(library.grab().save(out + QStringLiteral("/library.png")));
    }
};

QTEST_MAIN(TestOrganismEditor)
#include "test_organismeditor.moc"
