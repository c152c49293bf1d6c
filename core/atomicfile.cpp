// SPDX-License-Identifier: GPL-3.0-or-later
#include "atomicfile.h"

#include <QSaveFile>

namespace loco {

Result<void> writeFileAtomically(const QString &path, const QByteArray &bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        return Error{path.toStdString(), 0, 0, "cannot write: " + file.errorString().toStdString()};
    return success();
}

} // namespace loco
