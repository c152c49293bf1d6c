#include "atomicfile.h"

#include <QSaveFile>

namespace loco {

std::optional<std::string> writeFileAtomically(const QString &path, const QByteArray &bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        return "cannot write: " + file.errorString().toStdString();
    return std::nullopt;
}

} // namespace loco
