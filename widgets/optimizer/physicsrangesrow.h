// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "sim/physicsranges.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace loco {

// The Physics group's "Ranges…" row: train across physics ranges
// (docs/physics-ranges.md). The ranges come from a file (their intervals
// are edited there, where they can be read and kept beside the robot);
// the number of physics drawn and how their fitness combines are edited
// here. Shows a one-line summary; "none" trains on the physics above alone.
class PhysicsRangesRow final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PhysicsRangesRow)

public:
    explicit PhysicsRangesRow(QWidget *parent = nullptr);

    std::optional<PhysicsRanges> ranges() const;
    void setRanges(const std::optional<PhysicsRanges> &ranges); // does not emit changed()

    // Reads a ranges file into the row (emits changed()); the file's
    // located error otherwise, the row unchanged. The "Load…" action shows it.
    Result<void> loadFile(const QString &path);
    void clear(); // no ranges (emits changed() when there were some)

Q_SIGNALS:
    // The user loaded ranges ("sim_ranges"), cleared them ("sim_ranges.clear"),
    // changed their k ("sim_ranges.samples") or aggregate ("sim_ranges.aggregate"):
    // each its own undo step, so loading a file and then changing k undo apart.
    void changed(const QString &field);

protected:
    void changeEvent(QEvent *event) override;

private:
    void chooseFile();
    void edited(const QString &field);
    void showRanges();
    void retranslate();

    std::optional<PhysicsRanges> m_ranges;
    QLabel *m_summary = nullptr;
    QToolButton *m_button = nullptr;
    QSpinBox *m_samples = nullptr;
    QComboBox *m_aggregate = nullptr;
    QAction *m_loadAction = nullptr, *m_clearAction = nullptr;
    bool m_updating = false;
};

} // namespace loco
