// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"

#include <QPushButton>

#include <optional>

namespace loco {

class StudioDocument;

// "Record robot's Δx…": after the robot has run the gait it holds, asks how
// far it went and records that in the document as an undo step
// (SetRobotResultCommand), where the gait table shows it beside the
// simulation. The robot reports its hinges, not where it is, so the
// distance is the user's measurement. Disabled while the robot holds no
// gait the studio knows.
class RobotResultButton final : public QPushButton
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RobotResultButton)

public:
    RobotResultButton(StudioDocument *document, QWidget *parent = nullptr);

    // The gait the robot holds and its name; nullopt: none.
    void setGait(const std::optional<Gait> &gait, const QString &name);
    // Records `dx` (metres) for that gait as an undo step; false without one.
    bool record(double dx);

public Q_SLOTS:
    void ask(); // the dialog, then record()

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    StudioDocument *m_document;
    std::optional<Gait> m_gait;
    QString m_name;
};

} // namespace loco
