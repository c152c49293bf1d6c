// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/shaperun.h"

#include <QListWidget>

namespace loco {

// The shapes of a search as a grid of thumbnails, best first: each with
// its rank, name, healthy Δx and (with failures in the score) its worst
// single failure's Δx. Activating one (double click, Enter) emits
// shapeActivated with its key.
class ShapeGallery final : public QListWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ShapeGallery)

public:
    explicit ShapeGallery(QWidget *parent = nullptr);

    // Shows `run`'s shapes in its ranking; the selected shape stays selected.
    void showRun(const ShapeRun &run);
    void clearRun();

    static constexpr int KeyRole = Qt::UserRole; // the shape's key (std::string as QString)
    static constexpr int kThumbnailSize = 72;

Q_SIGNALS:
    void shapeActivated(const QString &key);

protected:
    void changeEvent(QEvent *event) override;

private:
    ShapeRun m_shown; // what the items say, for a language change
};

} // namespace loco
