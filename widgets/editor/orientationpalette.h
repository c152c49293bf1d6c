// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism/orientation.h"

#include <QButtonGroup>
#include <QWidget>

#include <array>
#include <optional>

class QLabel;
class QToolButton;

namespace loco {

// The editor's brush: eight tool buttons, one per module orientation
// (> ^ < v E N W S, shortcuts 1..8), and an eraser (shortcut 0). The
// shortcuts themselves are handled by the editor, which owns the focus.
class OrientationPalette final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(OrientationPalette)

public:
    explicit OrientationPalette(QWidget *parent = nullptr);

    // The orientation placed by a left click; nullopt is the eraser.
    std::optional<Orientation> brush() const;
    void setBrush(std::optional<Orientation> brush);

    // The orientations in shortcut order: key 1 selects kOrientations[0].
    static const std::array<Orientation, 8> &orientations();
    // "pitch, head east (>)": how the editor names a module's orientation.
    static QString orientationName(Orientation orientation);
    // A sentence on what the orientation does (axis, plane, positive angle).
    static QString orientationHelp(Orientation orientation);

Q_SIGNALS:
    void brushChanged();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    QButtonGroup m_group;
    std::array<QToolButton *, 9> m_buttons{}; // 8 orientations, then the eraser
    QLabel *m_label = nullptr;
};

} // namespace loco
