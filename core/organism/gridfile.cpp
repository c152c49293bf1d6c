#include "gridfile.h"

#include "gridlimits.h"
#include "gridwriter.h"
#include "atomicfile.h"

#include <QFile>
#include <QFileInfo>

namespace loco {

GridParseResult loadGridFile(const std::string &path)
{
    const QString qpath = QString::fromStdString(path);
    const QFileInfo info(qpath);
    auto failure = [&](std::string message) {
        return GridParseResult{Organism(), {Error{path, 0, 0, std::move(message)}}};
    };
    if (!info.exists())
        return failure("cannot open: no such file");
    if (info.isDir())
        return failure("cannot open: is a directory, expected a .grid file");
    QFile file(qpath);
    if (!file.open(QIODevice::ReadOnly))
        return failure("cannot open: " + file.errorString().toStdString());
    const QByteArray bytes = file.read(static_cast<qint64>(grid::kMaxFileBytes) + 1);
    if (file.error() != QFileDevice::NoError)
        return failure("cannot read: " + file.errorString().toStdString());
    return parseGrid(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), path);
}

std::optional<Error> saveGridFile(const Organism &organism, const std::string &path)
{
    if (auto why = writeFileAtomically(QString::fromStdString(path), QByteArray::fromStdString(writeGrid(organism))))
        return Error{path, 0, 0, *why};
    return std::nullopt;
}

} // namespace loco
