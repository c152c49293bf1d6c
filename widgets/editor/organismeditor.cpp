// SPDX-License-Identifier: GPL-3.0-or-later
#include "organismeditor.h"

#include "editormessages.h"
#include "editorpainter.h"
#include "document/griddraft.h"
#include "document/modulenumbering.h"
#include "document/setcellscommand.h"
#include "document/wavegait.h"
#include "modulepainter.h"
#include "orientationpalette.h"

#include "organism/gridlimits.h"
#include "organism/gridvalidator.h"

#include <QEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

namespace loco {

namespace {
constexpr double kMinZoom = 0.25;
constexpr double kMaxZoom = 8;
constexpr double kZoomStep = 1.25;
constexpr int kMaxListedFileProblems = 6;

bool exceedsLimits(const GridCells &cells)
{
    const GridFrame bounds = boundsOf(cells);
    return static_cast<int>(cells.size()) > grid::kMaxModules || bounds.rows > grid::kMaxRows
           || bounds.cols > grid::kMaxColumns;
}

Direction nextCounterClockwise(Direction d)
{
    switch (d) {
    case Direction::East: return Direction::North;
    case Direction::North: return Direction::West;
    case Direction::West: return Direction::South;
    case Direction::South: return Direction::East;
    }
    return Direction::East;
}
} // namespace

OrganismEditor::OrganismEditor(StudioDocument *document, QWidget *parent) : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAutoFillBackground(true);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    m_palette = new OrientationPalette(this);
    layout->addWidget(m_palette);
    m_gridSpace = new QSpacerItem(0, 0, QSizePolicy::Expanding, QSizePolicy::Expanding);
    layout->addSpacerItem(m_gridSpace);
    m_messages = new EditorMessages(this); // of a fixed height: the grid never jumps at an edit
    layout->addWidget(m_messages);
    connect(m_palette, &OrientationPalette::brushChanged, this, qOverload<>(&QWidget::update));

    retranslate();
    setDocument(document);
}

OrganismEditor::~OrganismEditor() = default;

void OrganismEditor::setDocument(StudioDocument *document)
{
    if (m_document == document)
        return;
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_stroke = {};
    m_current.reset();
    m_editShift.reset();
    m_fileProblems.clear();
    m_fileProblemCells.clear();
    if (m_document) {
        connect(m_document, &StudioDocument::cellsEdited, this, &OrganismEditor::onCellsEdited);
        connect(m_document, &StudioDocument::organismChanged, this, &OrganismEditor::onOrganismChanged);
        connect(m_document, &StudioDocument::failuresChanged, this, qOverload<>(&QWidget::update));
        // Whether the selected gait still fits the shape is said under the grid.
        connect(m_document, &StudioDocument::gaitsChanged, this, &OrganismEditor::updateProblemsLabel);
        connect(m_document, &StudioDocument::currentGaitChanged, this, &OrganismEditor::updateProblemsLabel);
    }
    onOrganismChanged();
}

std::optional<Orientation> OrganismEditor::brush() const
{
    return m_palette->brush();
}

void OrganismEditor::setBrush(std::optional<Orientation> brush)
{
    m_palette->setBrush(brush);
}

bool OrganismEditor::openFile(const QString &path, QString *message)
{
    if (!m_document)
        return false;
    const GridDraft draft = readGridDraft(path);
    if (!draft.readable) {
        if (message)
            *message = draft.failure;
        return false;
    }
    applyGridDraft(*m_document, draft, path); // clears the old marks, as any change does
    m_fileProblemCells = draft.problemCells;
    m_fileProblems.clear();
    for (const Error &e : draft.errors) {
        const QString text = QString::fromStdString(e.message);
        m_fileProblems << (e.line > 0 ? tr("line %1, column %2: %3").arg(e.line).arg(e.column).arg(text) : text);
    }
    if (message)
        *message = m_fileProblems.isEmpty() ? QString() : m_fileProblems.join(QLatin1Char('\n'));
    updateProblemsLabel();
    updateGeometry();
    update();
    return true;
}

void OrganismEditor::setZoom(double zoom)
{
    zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
    if (zoom == m_zoom)
        return;
    m_zoom = zoom;
    m_pinned.reset();
    clampScroll();
    update();
}

// ---------------------------------------------------------------------------
// Geometry

QRectF OrganismEditor::gridArea() const
{
    const QRect space = m_gridSpace->geometry();
    // Before the first layout pass the spacer has no geometry yet.
    return QRectF(space.isValid() && !space.isEmpty() ? space : rect());
}

GridFrame OrganismEditor::shownBounds() const
{
    GridFrame bounds;
    for (GridCell c : m_byNumber)
        bounds = bounds.united({c.row, c.col, 1, 1});
    return bounds;
}

// Of the cells the editor shows (m_byNumber): between an edit's
// cellsEdited() and its organismChanged(), still those before the edit.
GridLayout OrganismEditor::computeLayout() const
{
    std::vector<GridCell> shown = m_byNumber;
    shown.insert(shown.end(), m_fileProblemCells.begin(), m_fileProblemCells.end());
    const GridFrame frame = editingFrame(GridCells(), shown);
    if (m_stroke.mode != StrokeMode::None) {
        // Frozen during a drag; the frame only grows to show the new margin.
        GridLayout layout = m_stroke.layout;
        layout.growTo(frame);
        return layout;
    }
    if (m_pinned && m_document) {
        // Still after an edit, as long as the modules themselves stay in the
        // widget (the margin around them may be cut at the edge).
        GridLayout layout = *m_pinned;
        layout.growTo(frame);
        const GridFrame cells = shownBounds();
        const QRectF drawn = cells.isEmpty() ? QRectF()
                                             : QRectF(layout.cellRect({cells.top, cells.left}).topLeft(),
                                                      QSizeF(cells.cols * layout.cell(), cells.rows * layout.cell()));
        if (gridArea().adjusted(-0.5, -0.5, 0.5, 0.5).contains(drawn))
            return layout;
    }
    return GridLayout::fit(frame, gridArea(), m_zoom, m_scroll);
}

void OrganismEditor::clampScroll()
{
    const GridLayout layout = computeLayout();
    const QRectF area = gridArea();
    const double maxX = std::max(0.0, layout.frameRect().width() - area.width());
    const double maxY = std::max(0.0, layout.frameRect().height() - area.height());
    m_scroll = {std::clamp(m_scroll.x(), 0.0, maxX), std::clamp(m_scroll.y(), 0.0, maxY)};
}

// Keeps the grid point under `pos` in place while the cells grow or shrink.
void OrganismEditor::zoomAround(double zoom, QPointF pos)
{
    const GridLayout before = computeLayout();
    const QPointF grid = (pos - before.origin()) / before.cell();
    setZoom(zoom);
    const GridLayout after = computeLayout();
    const QPointF wanted = pos - grid * after.cell(); // origin that keeps `grid` at `pos`
    m_scroll = gridArea().topLeft() - (wanted + (after.frameRect().topLeft() - after.origin()));
    clampScroll();
    update();
}

QPoint OrganismEditor::cellCenter(int row, int col) const
{
    return computeLayout().cellRect({row, col}).center().toPoint();
}

int OrganismEditor::numberPixelSize() const
{
    return moduleNumberPixelSize(moduleSquareSide(computeLayout()));
}

std::optional<GridCell> OrganismEditor::cellAt(QPointF pos) const
{
    if (!gridArea().contains(pos))
        return std::nullopt;
    return computeLayout().cellAt(pos);
}

QSize OrganismEditor::sizeHint() const
{
    const GridFrame f = editingFrame(m_document ? m_document->cells() : GridCells(), m_fileProblemCells);
    const int w = std::clamp(f.cols * 48 + 12, 320, 960);
    const int h = std::clamp(f.rows * 48 + 12, 200, 720);
    return {std::max(w, m_palette->sizeHint().width() + 12),
            h + m_palette->sizeHint().height() + m_messages->sizeHint().height() + 24};
}

QSize OrganismEditor::minimumSizeHint() const
{
    // The palette, the message lines, and a grid still big enough to draw on.
    constexpr int kMinimumGridHeight = 140;
    return {std::max(240, m_palette->minimumSizeHint().width() + 12),
            m_palette->minimumSizeHint().height() + m_messages->sizeHint().height() + 24 + kMinimumGridHeight};
}

// ---------------------------------------------------------------------------
// Document state

// An edit, its undo or its redo: the drawing stays where it is and moves
// with the cells, and so do the cursor and a drag in progress.
void OrganismEditor::onCellsEdited(GridCell shift)
{
    if (m_stroke.mode == StrokeMode::None)
        m_pinned = computeLayout(); // still of the cells before the edit
    else
        m_stroke.layout.shift(shift);
    if (m_pinned)
        m_pinned->shift(shift);
    if (m_current)
        m_current = GridCell{m_current->row + shift.row, m_current->col + shift.col};
    if (m_stroke.mode != StrokeMode::None)
        m_stroke.last = {m_stroke.last.row + shift.row, m_stroke.last.col + shift.col};
    m_editShift = shift;
}

void OrganismEditor::onOrganismChanged()
{
    const std::optional<GridCell> edit = std::exchange(m_editShift, std::nullopt);
    if (!edit && m_stroke.mode == StrokeMode::None)
        m_pinned.reset(); // another robot (opened, replaced): fit its cells
    // A file's problem marks describe the file as loaded: any change ends them.
    m_fileProblems.clear();
    m_fileProblemCells.clear();
    const std::vector<GridCell> before = std::exchange(m_byNumber, {});
    m_stray.clear();
    if (m_document) {
        // GridCell orders by row, then column: the map iterates in reading order.
        std::vector<Module> modules;
        for (const auto &[cell, orientation] : m_document->cells()) {
            m_byNumber.push_back(cell);
            modules.push_back({0, cell.row, cell.col, orientation, 0, 0});
        }
        const auto parts = connectedParts(Organism({}, {}, std::move(modules)));
        if (parts.size() > 1) {
            const auto largest = std::max_element(parts.begin(), parts.end(), [](const auto &a, const auto &b) {
                return a.size() < b.size();
            });
            for (const auto &part : parts)
                if (&part != &*largest)
                    for (int id : part)
                        m_stray.insert(m_byNumber[static_cast<std::size_t>(id - 1)]);
        }
    }
    updateProblemsLabel();
    // The note says what the last change did to the numbers: an undo says
    // the reverse of its edit; another robot says nothing.
    setStatus(edit ? renumberingNote(before, *edit) : QString());
    if (m_stroke.mode == StrokeMode::None) {
        clampScroll();
        updateGeometry();
    }
    update();
}

void OrganismEditor::updateProblemsLabel()
{
    QStringList lines;
    bool problem = true;
    if (!m_document) {
        lines << tr("No document.");
    } else if (m_document->organism()) {
        problem = false;
        const Organism &o = *m_document->organism();
        lines << tr("Valid robot: %n module(s) in %1\u00d7%2 cells.", nullptr, o.moduleCount()).arg(o.rows()).arg(o.columns());
        // A gait is made for one shape (its hash): after an edit it waits
        // for the shape to come back, and the wave plays meanwhile.
        const int current = m_document->currentGait();
        if (current >= 0 && !m_document->gaitFits(current))
            lines << tr("The selected gait \u201c%1\u201d was made for another shape; the 3D view plays "
                        "\u201c%2\u201d until that shape is back.")
                         .arg(m_document->gaits()[static_cast<std::size_t>(current)].name, builtInWaveName());
    } else {
        lines << (m_document->cells().empty() ? tr("Empty grid: click a cell to place a module.")
                                              : tr("Not a valid robot yet (it can still be saved as a draft):"));
        // Diagnostics stay in English in every language (docs/robot-format.md).
        for (const Error &e : m_document->validationErrors())
            lines << QStringLiteral("\u2022 ") + QString::fromStdString(e.message);
    }
    if (!m_fileProblems.isEmpty()) {
        problem = true;
        lines << tr("Problems in the file, loaded as a draft:");
        for (qsizetype i = 0; i < std::min<qsizetype>(m_fileProblems.size(), kMaxListedFileProblems); ++i)
            lines << QStringLiteral("\u2022 ") + m_fileProblems[i];
        if (m_fileProblems.size() > kMaxListedFileProblems)
            lines << tr("\u2026 and %n more", nullptr, static_cast<int>(m_fileProblems.size() - kMaxListedFileProblems));
    }
    m_messages->setProblems(lines, problem);
    setAccessibleDescription(lines.join(QLatin1Char('\n')));
}

QString OrganismEditor::problemsText() const
{
    return m_messages->problemsText();
}

QString OrganismEditor::statusText() const
{
    return m_statusMessage;
}

void OrganismEditor::setStatus(const QString &message)
{
    // A drag over refused cells reports once, not once per cell.
    const bool repeated = message == m_statusMessage && m_stroke.mode != StrokeMode::None;
    m_statusMessage = message;
    m_messages->setStatus(message);
    if (!message.isEmpty() && !repeated)
        Q_EMIT statusMessage(message);
}

void OrganismEditor::retranslate()
{
    setAccessibleName(tr("Organism editor"));
    m_messages->problemsLabel()->setAccessibleName(tr("Validation messages"));
    m_messages->statusLabel()->setAccessibleName(tr("Editor status"));
    updateProblemsLabel();
}

void OrganismEditor::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

// ---------------------------------------------------------------------------
// Editing

// The cells, the cursor and a drag move with the edit's shift in
// onCellsEdited(); failures and training scenarios follow their modules in
// the command.
void OrganismEditor::pushCells(GridCells after, const char *text, int stroke, const char *strokeText)
{
    const GridCell shift = moveToOrigin(after);
    auto *command = new SetCellsCommand(m_document, m_document->cells(), std::move(after), QString(), stroke,
                                        QString(), shift);
    command->setTextSources(text, strokeText);
    m_document->undoStack()->push(command);
}

// Modules count in reading order, so an edit may renumber others: say so.
QString OrganismEditor::renumberingNote(const std::vector<GridCell> &before, GridCell shift) const
{
    GridCells beforeCells; // only where they were counts
    for (GridCell c : before)
        beforeCells[c] = Orientation{};
    const std::map<int, int> renumbering = moduleRenumbering(beforeCells, m_document->cells(), shift);
    QStringList moves;
    bool failuresMoved = false;
    for (const auto &[from, to] : renumbering) {
        if (from == to)
            continue;
        moves << QStringLiteral("%1→%2").arg(from).arg(to);
        failuresMoved = failuresMoved || m_document->failures().failures().count(to) > 0;
    }
    if (moves.isEmpty())
        return {};
    constexpr qsizetype kShown = 6;
    const QString list = moves.size() > kShown ? QStringList(moves.mid(0, kShown)).join(QStringLiteral(", ")) + QStringLiteral(", …")
                                               : moves.join(QStringLiteral(", "));
    return failuresMoved ? tr("Modules renumbered (they count in reading order): %1. Failures moved with their modules.")
                               .arg(list)
                         : tr("Modules renumbered (they count in reading order): %1.").arg(list);
}

bool OrganismEditor::applyAt(GridCell cell, StrokeMode mode, int stroke)
{
    if (!m_document)
        return false;
    const GridCells &before = m_document->cells();
    GridCells after = before;
    const auto existing = before.find(cell);
    if (mode == StrokeMode::Paint) {
        const std::optional<Orientation> brush = m_palette->brush();
        if (!brush)
            return applyAt(cell, StrokeMode::Erase, stroke);
        if (existing != before.end() && existing->second == *brush)
            return false;
        after[cell] = *brush;
        if (existing == before.end() && static_cast<int>(before.size()) >= grid::kMaxModules) {
            setStatus(tr("Cannot place a module: an organism has at most %n module(s).", nullptr, grid::kMaxModules));
            return false;
        }
        if (exceedsLimits(after)) {
            setStatus(tr("Cannot place a module there: an organism spans at most %1\u00d7%2 cells.")
                          .arg(grid::kMaxRows)
                          .arg(grid::kMaxColumns));
            return false;
        }
        pushCells(std::move(after), existing == before.end() ? QT_TR_NOOP("Place module") : QT_TR_NOOP("Change module"),
                  stroke, QT_TR_NOOP("Draw modules"));
        return true;
    }
    if (existing == before.end())
        return false;
    after.erase(cell);
    pushCells(std::move(after), QT_TR_NOOP("Remove module"), stroke, QT_TR_NOOP("Erase modules"));
    return true;
}

void OrganismEditor::rotateAt(std::optional<GridCell> cell, bool toggleKind)
{
    auto turned = [toggleKind](Orientation o) {
        if (toggleKind)
            o.kind = o.kind == HingeKind::Pitch ? HingeKind::Yaw : HingeKind::Pitch;
        else
            o.head = nextCounterClockwise(o.head); // the way positive yaw turns
        return o;
    };
    if (!m_document || !cell || !m_document->cells().count(*cell)) {
        // Away from modules R turns the brush, ready for the next click.
        if (const auto brush = m_palette->brush())
            m_palette->setBrush(turned(*brush));
        return;
    }
    GridCells after = m_document->cells();
    after[*cell] = turned(after[*cell]);
    pushCells(std::move(after), toggleKind ? QT_TR_NOOP("Swap pitch and yaw") : QT_TR_NOOP("Rotate module"), 0, nullptr);
}

int OrganismEditor::moduleNumber(GridCell cell) const
{
    const auto it = std::lower_bound(m_byNumber.begin(), m_byNumber.end(), cell);
    return it != m_byNumber.end() && *it == cell ? static_cast<int>(it - m_byNumber.begin()) + 1 : 0;
}

void OrganismEditor::moveCurrent(int dRow, int dCol)
{
    const GridFrame f = computeLayout().frame();
    GridCell c = m_current.value_or(GridCell{f.top + f.rows / 2, f.left + f.cols / 2});
    if (m_current) {
        c.row += dRow;
        c.col += dCol;
    }
    c.row = std::clamp(c.row, f.top, f.top + f.rows - 1);
    c.col = std::clamp(c.col, f.left, f.left + f.cols - 1);
    m_current = c;
    update();
}

// ---------------------------------------------------------------------------
// Input

bool OrganismEditor::event(QEvent *event)
{
    if (event->type() == QEvent::ShortcutOverride) {
        // Our single-key tools win over application shortcuts while we have focus.
        auto *key = static_cast<QKeyEvent *>(event);
        const auto mods = key->modifiers() & ~(Qt::KeypadModifier | Qt::ShiftModifier);
        const int k = key->key();
        const bool plain = mods == Qt::NoModifier
                           && ((k >= Qt::Key_0 && k <= Qt::Key_8) || k == Qt::Key_R || k == Qt::Key_Delete
                               || k == Qt::Key_Backspace || k == Qt::Key_Space || k == Qt::Key_Return
                               || k == Qt::Key_Enter || k == Qt::Key_Left || k == Qt::Key_Right
                               || k == Qt::Key_Up || k == Qt::Key_Down);
        const bool zoomKey = mods == Qt::ControlModifier
                             && (k == Qt::Key_Plus || k == Qt::Key_Equal || k == Qt::Key_Minus || k == Qt::Key_0);
        if (plain || zoomKey) {
            event->accept();
            return true;
        }
    } else if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        const auto cell = cellAt(help->pos());
        const QString text = cell ? cellToolTip(*cell) : QString();
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

QString OrganismEditor::cellToolTip(GridCell cell) const
{
    QStringList lines;
    if (const int id = moduleNumber(cell)) {
        const Orientation o = m_document->cells().at(cell);
        lines << tr("Module %1: %2").arg(id).arg(OrientationPalette::orientationName(o));
        lines << OrientationPalette::orientationHelp(o);
        if (m_stray.count(cell))
            lines << tr("Not connected to the largest part of the organism.");
        if (m_document->organism() && m_document->failures().failures().count(id)) {
            const std::string_view state = healthName(m_document->failures().failure(id).health);
            lines << tr("Failure: %1").arg(QString::fromLatin1(state.data(), static_cast<qsizetype>(state.size())));
        }
    }
    if (std::find(m_fileProblemCells.begin(), m_fileProblemCells.end(), cell) != m_fileProblemCells.end())
        lines << tr("The file has a problem here (see the messages under the grid).");
    return lines.join(QLatin1Char('\n'));
}

void OrganismEditor::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    const auto cell = cellAt(event->position());
    if (!cell || !m_document || m_stroke.mode != StrokeMode::None) {
        QWidget::mousePressEvent(event);
        return;
    }
    m_current = cell;
    if (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier)) {
        if (const int id = moduleNumber(*cell))
            Q_EMIT moduleFailureToggleRequested(id);
        return;
    }
    StrokeMode mode = StrokeMode::None;
    if (event->button() == Qt::LeftButton)
        mode = m_palette->brush() ? StrokeMode::Paint : StrokeMode::Erase;
    else if (event->button() == Qt::RightButton)
        mode = StrokeMode::Erase;
    if (mode == StrokeMode::None) {
        QWidget::mousePressEvent(event);
        return;
    }
    m_stroke = {mode, ++m_strokeCount, computeLayout(), *cell};
    applyAt(*cell, mode, m_stroke.serial);
    update();
}

void OrganismEditor::mouseMoveEvent(QMouseEvent *event)
{
    const auto cell = cellAt(event->position());
    if (cell != m_current && (cell || m_stroke.mode == StrokeMode::None)) {
        m_current = cell;
        update();
    }
    if (m_stroke.mode == StrokeMode::None || !cell)
        return;
    // Fast moves skip cells: paint every cell on the way, one step at a time.
    // Steps are relative, because an edit may shift the cells (and `last`).
    const int dRow = cell->row - m_stroke.last.row, dCol = cell->col - m_stroke.last.col;
    const int steps = std::max(std::abs(dRow), std::abs(dCol));
    auto along = [steps](int d, int i) { return static_cast<int>(std::lround(double(d) * i / steps)); };
    for (int i = 1; i <= steps; ++i) {
        m_stroke.last.row += along(dRow, i) - along(dRow, i - 1);
        m_stroke.last.col += along(dCol, i) - along(dCol, i - 1);
        applyAt(m_stroke.last, m_stroke.mode, m_stroke.serial);
    }
    m_current = m_stroke.last;
}

void OrganismEditor::mouseReleaseEvent(QMouseEvent *event)
{
    const bool ends = (m_stroke.mode == StrokeMode::Paint && event->button() == Qt::LeftButton)
                      || (m_stroke.mode == StrokeMode::Erase
                          && (event->button() == Qt::LeftButton || event->button() == Qt::RightButton));
    if (!ends) {
        QWidget::mouseReleaseEvent(event);
        return;
    }
    // The drawing stays where the stroke left it (see m_pinned).
    GridLayout last = m_stroke.layout;
    last.growTo(editingFrame(m_document ? m_document->cells() : GridCells(), m_fileProblemCells));
    m_pinned = last;
    m_stroke = {};
    clampScroll();
    updateGeometry();
    m_current = cellAt(event->position());
    update();
}

void OrganismEditor::leaveEvent(QEvent *event)
{
    if (m_stroke.mode == StrokeMode::None) {
        m_current.reset();
        update();
    }
    QWidget::leaveEvent(event);
}

void OrganismEditor::wheelEvent(QWheelEvent *event)
{
    const QPoint delta = event->angleDelta();
    if (event->modifiers() & Qt::ControlModifier) {
        if (delta.y() != 0)
            zoomAround(m_zoom * std::pow(kZoomStep, delta.y() / 120.0), event->position());
        event->accept();
        return;
    }
    // Plain wheel scrolls a grid zoomed beyond the widget; Shift scrolls sideways.
    const double step = computeLayout().cell();
    const bool sideways = event->modifiers() & Qt::ShiftModifier;
    const double dx = sideways ? delta.y() : delta.x(), dy = sideways ? 0 : delta.y();
    m_pinned.reset();
    m_scroll -= QPointF(dx, dy) / 120.0 * step;
    clampScroll();
    update();
    event->accept();
}

void OrganismEditor::resizeEvent(QResizeEvent *event)
{
    m_pinned.reset();
    QWidget::resizeEvent(event);
}

void OrganismEditor::keyPressEvent(QKeyEvent *event)
{
    const auto mods = event->modifiers() & ~Qt::KeypadModifier;
    const int key = event->key();
    if (mods == Qt::ControlModifier) {
        const QPointF centre = gridArea().center();
        if (key == Qt::Key_Plus || key == Qt::Key_Equal)
            zoomAround(m_zoom * kZoomStep, centre);
        else if (key == Qt::Key_Minus)
            zoomAround(m_zoom / kZoomStep, centre);
        else if (key == Qt::Key_0)
            setZoom(1.0);
        else
            return QWidget::keyPressEvent(event);
        return;
    }
    if ((mods & ~Qt::ShiftModifier) != Qt::NoModifier)
        return QWidget::keyPressEvent(event);
    const bool shift = mods & Qt::ShiftModifier;
    if (key >= Qt::Key_1 && key <= Qt::Key_8 && !shift) {
        setBrush(OrientationPalette::orientations()[static_cast<std::size_t>(key - Qt::Key_1)]);
    } else if (key == Qt::Key_0 && !shift) {
        setBrush(std::nullopt);
    } else if (key == Qt::Key_R) {
        rotateAt(m_current, shift);
    } else if (key == Qt::Key_Delete || key == Qt::Key_Backspace) {
        if (m_current)
            applyAt(*m_current, StrokeMode::Erase, 0);
    } else if (key == Qt::Key_Space || key == Qt::Key_Return || key == Qt::Key_Enter) {
        if (m_current)
            applyAt(*m_current, m_palette->brush() ? StrokeMode::Paint : StrokeMode::Erase, 0);
        else
            moveCurrent(0, 0);
    } else if (key == Qt::Key_Left) {
        moveCurrent(0, -1);
    } else if (key == Qt::Key_Right) {
        moveCurrent(0, 1);
    } else if (key == Qt::Key_Up) {
        moveCurrent(-1, 0);
    } else if (key == Qt::Key_Down) {
        moveCurrent(1, 0);
    } else {
        return QWidget::keyPressEvent(event);
    }
    update();
}

// ---------------------------------------------------------------------------
// Painting

void OrganismEditor::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    const QRectF area = gridArea();
    EditorScene scene;
    if (m_document) {
        scene.cells = &m_document->cells();
        // Failure ids refer to the valid organism's modules.
        if (m_document->organism())
            scene.failures = &m_document->failures();
    }
    scene.stray = &m_stray;
    scene.fileProblems = &m_fileProblemCells;
    scene.current = m_current;
    scene.brush = m_palette->brush();
    scene.preview = m_document && m_stroke.mode == StrokeMode::None;
    paintEditorGrid(painter, area, computeLayout(), scene, palette());
    painter.setPen(QPen(hasFocus() ? palette().color(QPalette::Highlight) : palette().color(QPalette::Mid), 1));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(area.adjusted(0.5, 0.5, -0.5, -0.5));
}

} // namespace loco
