// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "error.h"
#include "studiodocument.h"

#include <QString>

#include <vector>

namespace loco {

// What a .grid file holds as far as the editor can tell: the strict parser's
// verdict plus, for a broken file, the module cells that are still readable.
struct GridDraft
{
    bool readable = false;      // false: nothing to load (see failure)
    QString failure;            // why the file cannot be loaded at all
    GridCells cells;            // module cells, top-left at row 0, column 0
    QString name;
    QString description;
    Errors errors;              // the strict parser's problems; empty when valid
    std::vector<GridCell> problemCells; // grid cells (same frame as cells) an error points at
};

// Reads any file. A valid file gives its organism's cells. A file with
// problems whose characters are still mostly recognisable gives every module
// character at its row and column (other characters are ignored) plus the
// errors. A missing file, a directory, a file over 1 MiB, or bytes with no
// module characters among mostly unknown ones are not readable.
GridDraft readGridDraft(const QString &path);

// Puts a readable draft into the document: clears the undo stack (the old
// commands edit cells that are gone), sets file name, cells, name, description.
void applyGridDraft(StudioDocument &document, const GridDraft &draft, const QString &path);

// Loads a file into the document (cells, name, description, file name) and
// clears its undo stack. A file with problems loads as a draft and `message`
// lists the problems; returns false, document untouched, when unreadable.
bool loadGridIntoDocument(StudioDocument &document, const QString &path, QString *message);

// The .grid text of the document's cells: writeGrid's text for a valid
// organism; for a draft the same format with the cells as they are, so it
// reloads as the same draft.
QString gridTextOf(const StudioDocument &document);

} // namespace loco
