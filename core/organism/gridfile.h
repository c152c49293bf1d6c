// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gridparser.h"
#include "result.h"

#include <string>

namespace loco {

// Reads (readBoundedFile, files::kRobot) and parses a .grid file. A missing
// file, a directory, a device or a stream over the size limit gives an
// error instead of an organism; at most the limit plus one byte is ever read.
GridParseResult loadGridFile(const std::string &path);

// Writes atomically (temporary file + rename): on failure the old file stays.
Result<void> saveGridFile(const Organism &organism, const std::string &path);

} // namespace loco
