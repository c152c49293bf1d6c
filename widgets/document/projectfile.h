// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "error.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace loco {

class StudioDocument;

// Project files (.locoproj): JSON with a format version holding the
// organism (valid or draft), the failure scenario, the named gaits, the
// optimizer and physics settings and the run histories
// (docs/project-format.md).
class ProjectFile final
{
public:
    static constexpr int kFormatVersion = 1;
    // The member a crash-recovery copy adds: the file its work belongs to.
    static constexpr const char *kRecoveryOfKey = "recovery_of";

    // What a recovery copy says about itself before it is restored.
    struct RecoveryCopy
    {
        QString robotName; // the organism's name ("" when unnamed)
        QString workFile;  // the .locoproj or .grid the work came from; "" when never saved
    };

    static QByteArray toJson(const StudioDocument &document);
    // Replaces `document` (StudioDocument::replace) only when the whole file
    // is good; otherwise returns the error and leaves the document exactly
    // as it was.
    static std::optional<Error> fromJson(const QByteArray &json, const QString &fileName, StudioDocument &document);

    // Atomic write (temporary file + rename).
    static std::optional<Error> save(const StudioDocument &document, const QString &path);
    static std::optional<Error> load(const QString &path, StudioDocument &document);

    // A recovery copy: the project plus `workFile`, the file the work was
    // opened from or last saved to ("" for none), so a restored copy is
    // saved where it belongs.
    static std::optional<Error> saveRecoveryCopy(const StudioDocument &document, const QString &copyPath,
                                                 const QString &workFile);
    // Reads a recovery copy's name and work file; with a document, also
    // restores the copy into it (as load does).
    static std::optional<RecoveryCopy> readRecoveryCopy(const QString &copyPath, StudioDocument *document = nullptr,
                                                        Error *error = nullptr);

private:
    static QJsonObject toObject(const StudioDocument &document);
    static std::optional<Error> readFile(const QString &path, QByteArray &bytes);
};

} // namespace loco
