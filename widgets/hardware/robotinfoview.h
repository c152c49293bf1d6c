// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/messages.h"
#include "organism/organism.h"

#include <QGroupBox>

#include <optional>

class QLabel;

namespace loco {

// The connected robot as the panel shows it: its hello (id, firmware,
// modules, organism), whether it is the document's organism (by content
// hash), and its state from the last telemetry.
class RobotInfoView final : public QGroupBox
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RobotInfoView)

public:
    explicit RobotInfoView(QWidget *parent = nullptr);

    // nullopt hello: no robot. Returns organismMatches().
    bool setRobot(const std::optional<Hello> &hello, const std::optional<Organism> &document);
    // nullptr: no telemetry (clears the state line).
    void setTelemetry(const Telemetry *telemetry);
    bool organismMatches() const { return m_matches; }

    QString infoText() const;
    QString checkText() const;
    QString stateText() const;

protected:
    void changeEvent(QEvent *event) override;

private:
    void refresh();
    QString stateName(std::uint8_t state) const;

    QLabel *m_info = nullptr;
    QLabel *m_check = nullptr;
    QLabel *m_state = nullptr;
    std::optional<Hello> m_hello;
    std::optional<Organism> m_document;
    std::optional<Telemetry> m_telemetry;
    bool m_matches = false;
};

} // namespace loco
