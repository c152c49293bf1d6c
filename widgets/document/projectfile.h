#pragma once

#include "error.h"

#include <QString>

#include <optional>

namespace loco {

class StudioDocument;

// Project files (.locoproj): JSON with a format version holding the
// organism (valid or draft), the failure scenario, the named gaits, the
// optimizer settings and the run histories (docs/project-format.md).
class ProjectFile final
{
public:
    static constexpr int kFormatVersion = 1;

    static QByteArray toJson(const StudioDocument &document);
    // Fills `document` only when the whole file is good; otherwise returns
    // the error and leaves the document exactly as it was.
    static std::optional<Error> fromJson(const QByteArray &json, const QString &fileName, StudioDocument &document);

    // Atomic write (temporary file + rename).
    static std::optional<Error> save(const StudioDocument &document, const QString &path);
    static std::optional<Error> load(const QString &path, StudioDocument &document);
};

} // namespace loco
