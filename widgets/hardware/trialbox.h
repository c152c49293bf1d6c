// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "hardware/trialrunner.h"
#include "organism/organism.h"

#include <QGroupBox>
#include <QMessageBox>
#include <QPointer>

#include <memory>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSettings;

namespace loco {

class PoseSource;
class RobotClient;
class TrialPrediction;

// The Hardware dock's trials: where poses come from (a user setting: the
// lab's camera, not the project's), a Trial button that runs the gait the
// robot holds through TrialRunner — put back by a reset request when the
// robot takes one, else after the user confirms it in a dialog — and the
// read-out "robot 0.21 m, simulator 0.33 m: 64 %" beside the simulator's
// prediction for the same gait, physics and seconds. Every measured Δx is
// handed on (trialMeasured) for the document, where it is an undo step.
class TrialBox final : public QGroupBox
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TrialBox)

public:
    static constexpr const char *kPoseFromKey = "hardware/poseFrom";
    static constexpr const char *kSecondsKey = "hardware/trialSeconds";

    TrialBox(QSettings &settings, QWidget *parent = nullptr);
    ~TrialBox() override;

    // The connected robot's client (nullptr: none) and the link URL it was opened with.
    void setClient(RobotClient *client, const QString &linkUrl);
    // The gait the robot holds, its name, and the document's organism; nullopt: none known.
    void setRobotGait(const std::optional<Gait> &gait, const QString &name, const std::optional<Organism> &organism);
    // The robot is moving for another reason (Start), or may not be commanded.
    void setBlocked(bool blocked, const QString &why);

    // The pose source a trial reads: the field, or the tracker beside the link.
    QString poseUrl() const;
    QString readOut() const;
    bool isRunning() const;
    QPushButton *trialButton() const { return m_trial; }
    QLineEdit *poseField() const { return m_poseFrom; }
    QDoubleSpinBox *secondsBox() const { return m_seconds; }
    // The put-back dialog while it is open (tests), else nullptr.
    QMessageBox *putBackDialog() const { return m_dialog; }

public Q_SLOTS:
    void runTrial();
    void cancel();

Q_SIGNALS:
    // A trial measured the robot's Δx (m) for `gait`.
    void trialMeasured(const loco::Gait &gait, double dx);
    // The read-out, and the gait time (s) its trial ended at, for the plot.
    void readOutChanged(const QString &text, double endGaitTime);
    void trialStarted();
    void statusChanged(const QString &text, bool error);

protected:
    void changeEvent(QEvent *event) override;

private:
    void start(bool reset);
    void onFinished(const TrialRecord &record);
    void onFailed(const QString &message);
    void showReadOut();
    void askPutBack();
    void updateControls();
    void retranslate();

    QSettings &m_settings;
    QLabel *m_poseLabel = nullptr;
    QLineEdit *m_poseFrom = nullptr;
    QLabel *m_secondsLabel = nullptr;
    QDoubleSpinBox *m_seconds = nullptr;
    QPushButton *m_trial = nullptr;
    QLabel *m_readOut = nullptr;
    QPointer<QMessageBox> m_dialog;

    QPointer<RobotClient> m_client;
    QString m_linkUrl;
    std::optional<Gait> m_gait;
    QString m_gaitName;
    std::optional<Organism> m_organism;
    bool m_blocked = false;
    QString m_blockedWhy;
    std::optional<bool> m_resetAllowed; // per connection: learnt from the first trial
    bool m_retryByHand = false;
    std::unique_ptr<PoseSource> m_poses;
    std::unique_ptr<TrialRunner> m_runner;
    std::unique_ptr<TrialPrediction> m_prediction;
    std::optional<TrialRecord> m_record; // the trial waiting for its prediction
    double m_lastRobotDx = 0, m_lastSimDx = 0;
    bool m_hasReadOut = false;
};

} // namespace loco
