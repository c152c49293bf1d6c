// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <QByteArray>
#include <QString>

#include <cstdint>

namespace loco {

// What a program expects to find at a path it reads, and the most it reads
// of it: named in the messages ("is a directory, expected a gait file",
// "file is larger than the 16 MiB limit for gait files").
struct FileKind
{
    const char *expected;  // "a gait file (.json)"
    const char *plural;    // "gait files"
    std::int64_t limit;    // bytes; one more is never read
};

// Every kind of file the programs read, in one place (docs/architecture.md,
// "Reading files"). The limits are far above any real file of the kind and
// keep a wrong path (/dev/zero, an endless pipe) from eating memory.
namespace files {
inline constexpr std::int64_t kKiB = 1024;
inline constexpr std::int64_t kMiB = 1024 * kKiB;
inline constexpr FileKind kRobot{"a .grid file", "robot files", 1 * kMiB}; // grid::kMaxFileBytes
inline constexpr FileKind kGait{"a gait file (.json)", "gait files", 16 * kMiB};
// A library holds a gait per failure scenario: pairs of a large robot's
// modules in several modes are hundreds of gaits.
inline constexpr FileKind kGaitLibrary{"a gait library (.json)", "gait libraries", 64 * kMiB};
inline constexpr FileKind kSimConfig{"a physics file (.json)", "physics files", 1 * kMiB};
inline constexpr FileKind kScenarios{"a scenario list (.json)", "scenario lists", 16 * kMiB};
inline constexpr FileKind kCheckpoint{"a checkpoint (.json)", "checkpoints", 256 * kMiB};
inline constexpr FileKind kExperimentSpec{"a study spec (.json)", "study specs", 16 * kMiB};
inline constexpr FileKind kStudyFile{"a study file", "study files", 256 * kMiB};
inline constexpr FileKind kLinkKey{"a key file", "key files", 64 * kKiB};
inline constexpr FileKind kPairingStore{"the pairing file", "pairing files", 16 * kMiB};
inline constexpr FileKind kProject{"a project file (.locoproj)", "projects", 64 * kMiB};
inline constexpr FileKind kRobotProfile{"a robot profile (.json)", "robot profiles", 1 * kMiB};
inline constexpr FileKind kCalibrationRecording{"a calibration recording (.json)", "calibration recordings", 256 * kMiB};
inline constexpr FileKind kHistory{"a history file (.csv)", "history files", 256 * kMiB};
inline constexpr FileKind kRefinementRecord{"a refinement record (.jsonl)", "refinement records", 64 * kMiB};
} // namespace files

// Reads the whole file at `path`, at most kind.limit bytes: a regular file,
// a FIFO or pipe (read to its end), a device. Refuses, with an Error whose
// file is `path` and which says what was expected:
//   "cannot open: no such file", "cannot open: REASON" (permissions, ...),
//   "cannot open: is a directory, expected KIND",
//   "file is larger than the N MiB limit for KINDS" (a regular file by its
//   size before any byte is read; a stream once it passes the limit),
//   "cannot read: REASON".
// Opening a FIFO waits for its writer, as every program's open does.
Result<QByteArray> readBoundedFile(const QString &path, const FileKind &kind);
Result<QByteArray> readBoundedFile(const std::string &path, const FileKind &kind);

// What readBoundedFile would refuse before reading a byte (a missing path,
// a directory, a regular file over the limit), with the same messages,
// without opening the file: a FIFO named here is still unread for the
// reader that comes after.
Result<void> checkBoundedFile(const QString &path, const FileKind &kind);

// "1024 KiB", "16 MiB": a limit as the messages name it.
std::string fileLimitText(std::int64_t bytes);

} // namespace loco
