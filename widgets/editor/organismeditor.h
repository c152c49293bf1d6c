// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gridlayout.h"
#include "organism/orientation.h"
#include "document/studiodocument.h"

#include <QPointer>
#include <QWidget>

#include <map>
#include <optional>
#include <set>
#include <vector>

class QSpacerItem;

namespace loco {

class EditorMessages;
class OrientationPalette;

// The organism editor: paints the document's cells on a grid with a margin
// of empty cells to grow into, and edits them through undo commands on the
// document's stack. Left click/drag places the palette's brush, right
// click/drag erases, R rotates the module under the cursor (Shift+R swaps
// pitch and yaw), Ctrl+click asks to toggle a module's failure. Validation
// messages are shown under the grid, problem modules are marked on it.
// The drawing stays still through edits and their undo: the cell size and
// the grid's place change only with a resize, a zoom, a scroll or another
// robot opened, and the messages under the grid keep their height.
class OrganismEditor final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(OrganismEditor)

public:
    explicit OrganismEditor(StudioDocument *document = nullptr, QWidget *parent = nullptr);
    ~OrganismEditor() override;

    StudioDocument *document() const { return m_document; }
    void setDocument(StudioDocument *document);

    OrientationPalette *orientationPalette() const { return m_palette; }
    std::optional<Orientation> brush() const; // nullopt: the eraser
    void setBrush(std::optional<Orientation> brush);

    // Loads any .grid file into the document (see loadGridIntoDocument) and,
    // for a draft, marks the file's problems on the grid until the next edit.
    bool openFile(const QString &path, QString *message = nullptr);

    // 1 fits the grid into the widget; Ctrl+wheel, Ctrl++ and Ctrl+- change it.
    double zoom() const { return m_zoom; }
    void setZoom(double zoom);

    // Widget coordinates of a cell's centre (document rows and columns; the
    // margin cells have rows and columns -1, rows(), ...). For tests and tools.
    QPoint cellCenter(int row, int col) const;
    std::optional<GridCell> cellAt(QPointF pos) const;
    // The pixel size module numbers are drawn at now (two digits beside a
    // sideways head may be narrower); 0 when the cells are too small for a
    // readable number (kMinNumberPixels).
    int numberPixelSize() const;
    // The cell R, Delete and Space act on: under the mouse, or moved by arrows.
    std::optional<GridCell> currentCell() const { return m_current; }

    // Modules outside the largest connected part, drawn as problems.
    const std::set<GridCell> &strayCells() const { return m_stray; }
    const std::vector<GridCell> &fileProblemCells() const { return m_fileProblemCells; }
    QString problemsText() const;
    QString statusText() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

Q_SIGNALS:
    // Ctrl+click on a module; the failure panel decides what it means.
    void moduleFailureToggleRequested(int moduleId);
    // Why an edit was refused, and other short notes for a status bar.
    void statusMessage(const QString &message);

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    enum class StrokeMode { None, Paint, Erase };
    // A mouse drag in progress: its edits merge into one undo step, and the
    // layout stays put so that the cells do not slide under the cursor.
    struct Stroke
    {
        StrokeMode mode = StrokeMode::None;
        int serial = 0;
        GridLayout layout;
        GridCell last;
    };

    QRectF gridArea() const;
    GridFrame shownBounds() const; // of m_byNumber
    GridLayout computeLayout() const;
    void clampScroll();
    void zoomAround(double zoom, QPointF pos);

    void onCellsEdited(GridCell shift);
    void onOrganismChanged();
    void updateProblemsLabel();
    void setStatus(const QString &message);
    void retranslate();

    bool applyAt(GridCell cell, StrokeMode mode, int stroke);
    void rotateAt(std::optional<GridCell> cell, bool toggleKind);
    // `text` and `strokeText` are translation sources (QT_TR_NOOP), so the
    // undo stack can name the edit in the current language.
    void pushCells(GridCells after, const char *text, int stroke, const char *strokeText);
    // What an edit (or its undo) did to the numbers, from the cells before it.
    QString renumberingNote(const std::vector<GridCell> &before, GridCell shift) const;
    void moveCurrent(int dRow, int dCol);
    int moduleNumber(GridCell cell) const; // 0: no module
    QString cellToolTip(GridCell cell) const;

    QPointer<StudioDocument> m_document;
    OrientationPalette *m_palette = nullptr;
    EditorMessages *m_messages = nullptr;
    QSpacerItem *m_gridSpace = nullptr; // the layout's room for the grid

    std::vector<GridCell> m_byNumber;    // cell of module n at n-1, reading order
    std::set<GridCell> m_stray;
    std::vector<GridCell> m_fileProblemCells;
    QStringList m_fileProblems;

    double m_zoom = 1.0;
    QPointF m_scroll; // pixels scrolled when the zoomed grid overflows
    std::optional<GridCell> m_current;
    Stroke m_stroke;
    // The layout of the last edit, kept so the drawing stays still under the
    // cursor from one click to the next and through undo and redo; it only
    // grows, and a resize, a zoom, a scroll or another robot (open, replace)
    // lets the grid fit again.
    std::optional<GridLayout> m_pinned;
    // Set by cellsEdited() for the organismChanged() that follows it: the
    // change is an edit or its undo, not another robot.
    std::optional<GridCell> m_editShift;
    int m_strokeCount = 0;
    QString m_statusMessage;
};

} // namespace loco
