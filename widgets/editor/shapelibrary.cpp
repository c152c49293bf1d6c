// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapelibrary.h"

#include "document/griddraft.h"
#include "modulepainter.h"
#include "robotdescriptions.h"

#include <QDir>
#include <QEvent>

namespace loco {

namespace {
constexpr int kIconSize = 40;
} // namespace

ShapeLibrary::ShapeLibrary(const QString &directory, QWidget *parent) : QListWidget(parent)
{
    setIconSize(QSize(kIconSize, kIconSize));
    setWordWrap(true);
    setUniformItemSizes(false);
    setSpacing(2);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setAccessibleName(tr("Shape library"));
    connect(this, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        if (item)
            Q_EMIT shapeChosen(item->data(PathRole).toString());
    });
    setDirectory(directory);
}

void ShapeLibrary::setDirectory(const QString &directory)
{
    m_directory = directory;
    refresh();
}

void ShapeLibrary::refresh()
{
    clear();
    if (m_directory.isEmpty())
        return;
    const QDir dir(m_directory);
    const QFileInfoList files = dir.entryInfoList({QStringLiteral("*.grid")}, QDir::Files | QDir::Readable,
                                                  QDir::Name | QDir::IgnoreCase);
    for (const QFileInfo &file : files) {
        const QString path = file.absoluteFilePath();
        GridDraft draft = readGridDraft(path);
        draft.description = RobotDescriptions::translated(path, draft.description); // a shipped robot's, in Czech too
        const QString name = draft.readable && !draft.name.isEmpty() ? draft.name : file.completeBaseName();
        QString text = name;
        QString tip = draft.description;
        if (!draft.readable || !draft.errors.empty()) {
            text += QLatin1Char(' ') + tr("(has problems)");
            const QString why =
                draft.readable ? QString::fromStdString(draft.errors.front().toString()) : draft.failure;
            tip += (tip.isEmpty() ? QString() : QStringLiteral("\n")) + why;
        }
        if (!draft.description.isEmpty())
            text += QLatin1Char('\n') + draft.description;
        auto *item = new QListWidgetItem(QIcon(cellsThumbnail(draft.cells, kIconSize)), text, this);
        item->setData(PathRole, path);
        item->setData(NameRole, name);
        item->setToolTip(tip.isEmpty() ? path : tip + QLatin1Char('\n') + path);
        item->setData(Qt::AccessibleTextRole, name);
        item->setData(Qt::AccessibleDescriptionRole, draft.description);
    }
}

void ShapeLibrary::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        setAccessibleName(tr("Shape library"));
        refresh();
    }
    QListWidget::changeEvent(event);
}

} // namespace loco
