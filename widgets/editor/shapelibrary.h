// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QListWidget>

namespace loco {

// The robot shapes of a folder (by default the shipped robots/): one entry
// per .grid file with its name, description and a thumbnail. Activating an
// entry (double click, Enter) emits shapeChosen with the file's path.
class ShapeLibrary final : public QListWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ShapeLibrary)

public:
    explicit ShapeLibrary(const QString &directory = QString(), QWidget *parent = nullptr);

    QString directory() const { return m_directory; }
    void setDirectory(const QString &directory);
    // Reads the folder again (files added, edited or removed).
    void refresh();

    static constexpr int PathRole = Qt::UserRole;     // the file's absolute path
    static constexpr int NameRole = Qt::UserRole + 1; // the robot's name

Q_SIGNALS:
    void shapeChosen(const QString &path);

protected:
    void changeEvent(QEvent *event) override;

private:
    QString m_directory;
};

} // namespace loco
