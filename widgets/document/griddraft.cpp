// SPDX-License-Identifier: GPL-3.0-or-later
#include "griddraft.h"

#include "boundedfile.h"
#include "organism/gridlimits.h"
#include "organism/gridparser.h"
#include "organism/gridwriter.h"

#include <QCoreApplication>

#include <algorithm>
#include <climits>
#include <map>
#include <string_view>

namespace loco {

namespace {

QString translate(const char *text)
{
    return QCoreApplication::translate("loco::GridDraft", text);
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool isKeyStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isKeyChar(char c) { return isKeyStart(c) || (c >= '0' && c <= '9') || c == '_' || c == '-'; }

// Same rule as the strict parser: `key:` at the start of the line.
bool isHeaderLine(std::string_view line)
{
    std::size_t i = 0;
    while (i < line.size() && isBlank(line[i]))
        ++i;
    if (i >= line.size() || !isKeyStart(line[i]))
        return false;
    while (i < line.size() && isKeyChar(line[i]))
        ++i;
    while (i < line.size() && isBlank(line[i]))
        ++i;
    return i < line.size() && line[i] == ':';
}

// A lenient reading of the grid rows: line and row bookkeeping as the strict
// parser does it, every module character kept at its cell, the rest counted.
struct LenientGrid
{
    GridCells cells;
    std::map<int, int> rowOfLine; // 1-based file line -> grid row
    int recognised = 0;           // module and empty-cell characters
    int unknown = 0;
};

LenientGrid scanLeniently(std::string_view text)
{
    LenientGrid grid;
    if (text.starts_with("\xEF\xBB\xBF"))
        text.remove_prefix(3);
    bool started = false;
    int row = 0;
    int lineNo = 0;
    while (!text.empty()) {
        const std::size_t nl = text.find('\n');
        std::string_view line = text.substr(0, nl);
        text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
        ++lineNo;
        while (!line.empty() && isBlank(line.back()))
            line.remove_suffix(1);
        std::size_t first = 0;
        while (first < line.size() && isBlank(line[first]))
            ++first;
        if (first == line.size()) {
            if (started)
                ++row;
            continue;
        }
        if (line[first] == '#' || isHeaderLine(line))
            continue;
        started = true;
        const int thisRow = row++;
        grid.rowOfLine[lineNo] = thisRow;
        int column = -1;
        for (const char ch : line) {
            const auto byte = static_cast<unsigned char>(ch);
            if ((byte & 0xC0) == 0x80)
                continue; // a UTF-8 continuation byte belongs to the previous character
            ++column;
            if (ch == '#')
                break;
            if (ch == '.' || ch == ' ') {
                ++grid.recognised;
            } else if (auto o = orientationFromChar(ch)) {
                ++grid.recognised;
                // The editor's limits hold for drafts too.
                if (thisRow < grid::kMaxRows && column < grid::kMaxColumns
                    && static_cast<int>(grid.cells.size()) < grid::kMaxModules)
                    grid.cells[{thisRow, column}] = *o;
            } else {
                ++grid.unknown;
            }
        }
    }
    return grid;
}

GridDraft failed(const QString &path, const QString &message)
{
    GridDraft draft;
    draft.failure = QStringLiteral("%1: %2").arg(path, message);
    return draft;
}

} // namespace

GridDraft readGridDraft(const QString &path)
{
    // The reader every program uses: never more than the limit plus one
    // byte, so a device or an endless pipe cannot hang us.
    const Result<QByteArray> read = readBoundedFile(path, files::kRobot);
    if (!read)
        return failed(path, translate(read.error().message.c_str()));
    const QByteArray &bytes = *read;

    const std::string_view text(bytes.constData(), static_cast<std::size_t>(bytes.size()));
    GridParseResult strict = parseGrid(text, path.toStdString());
    GridDraft draft;
    draft.readable = true;
    draft.name = QString::fromStdString(strict.organism.name());
    draft.description = QString::fromStdString(strict.organism.description());
    if (strict.ok()) {
        draft.cells = StudioDocument::cellsOf(strict.organism);
        return draft;
    }

    const LenientGrid grid = scanLeniently(text);
    const bool mostlyRecognisable = grid.recognised >= grid.unknown;
    if (!mostlyRecognisable || (grid.cells.empty() && grid.unknown > 0))
        return failed(path, translate("not a robot grid: no recognisable module cells (%1)")
                                .arg(QString::fromStdString(strict.errors.front().message)));

    // Shift to the top-left corner, as an Organism would, so that the draft's
    // cells and the problem marks share the document's frame.
    int top = 0, left = 0;
    if (!grid.cells.empty()) {
        top = INT_MAX;
        left = INT_MAX;
        for (const auto &[cell, o] : grid.cells) {
            top = std::min(top, cell.row);
            left = std::min(left, cell.col);
        }
    }
    for (const auto &[cell, o] : grid.cells)
        draft.cells[{cell.row - top, cell.col - left}] = o;
    for (const Error &e : strict.errors) {
        const auto row = grid.rowOfLine.find(e.line);
        if (row != grid.rowOfLine.end() && e.column > 0) {
            const GridCell cell{row->second - top, e.column - 1 - left};
            if (std::find(draft.problemCells.begin(), draft.problemCells.end(), cell) == draft.problemCells.end())
                draft.problemCells.push_back(cell);
        }
    }
    draft.errors = std::move(strict.errors);
    return draft;
}

void applyGridDraft(StudioDocument &document, const GridDraft &draft, const QString &path)
{
    document.undoStack()->clear();
    document.setFileName(path);
    document.setGrid(draft.cells, draft.name, draft.description);
}

bool loadGridIntoDocument(StudioDocument &document, const QString &path, QString *message)
{
    const GridDraft draft = readGridDraft(path);
    if (!draft.readable) {
        if (message)
            *message = draft.failure;
        return false;
    }
    applyGridDraft(document, draft, path);
    if (message) {
        message->clear();
        if (!draft.errors.empty()) {
            QStringList lines{translate("The file has problems; its readable modules are loaded as a draft:")};
            for (const Error &e : draft.errors)
                lines << QString::fromStdString(e.toString());
            *message = lines.join(QLatin1Char('\n'));
        }
    }
    return true;
}

QString gridTextOf(const StudioDocument &document)
{
    if (document.organism())
        return QString::fromStdString(writeGrid(*document.organism()));
    // A draft: an Organism holds any modules, valid or not, and writeGrid
    // writes exactly those cells, so both texts follow the same rules.
    std::vector<Module> modules;
    for (const auto &[cell, orientation] : document.cells())
        modules.push_back({0, cell.row, cell.col, orientation, 0, 0});
    const Organism draft(document.name().toStdString(), document.description().toStdString(), std::move(modules));
    std::string text = writeGrid(draft);
    std::string note = "# Draft: not yet a valid robot.\n";
    for (const Error &e : document.validationErrors())
        note += "#   " + e.message + "\n";
    text.insert(text.find('\n') + 1, note);
    return QString::fromStdString(text);
}

} // namespace loco
