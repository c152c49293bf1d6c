// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/playedscene.h"
#include "gait/gait.h"
#include "gait/gaitlibrary.h"
#include "hardware/linkkey.h"
#include "hardware/messages.h"
#include "hardwarestatusline.h"

#include <QDateTime>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>

class QAction;
class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSettings;
class QToolButton;

namespace loco {

class RobotClient;
class RobotInfoView;
class RobotResultButton;
class SetpointStreamer;
class SignalsJob;
class StudioDocument;
class TelemetryPlot;
class TrialBox;

// The studio's end of a real robot (or loco-robotd): connects to a link URL
// (remembered in the settings), shows the robot's hello and whether it is
// the document's organism, pushes the played scene's gait with progress, starts
// and stops it (sine gaits on the modules' own oscillators, coupled CPGs
// streamed from here), and plots telemetry against the simulation of the
// same scene (gait, physics, failures). Another document clears the plot. Nothing here waits on the link: RobotClient reports through
// signals. The emergency stop is enabled whenever a robot is connected.
class HardwarePanel final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(HardwarePanel)

public:
    // Settings keys read and written here.
    static constexpr const char *kUrlKey = "hardware/url";
    static constexpr const char *kRecentUrlsKey = "hardware/recentUrls";

    HardwarePanel(StudioDocument *document, QSettings &settings, QWidget *parent = nullptr);
    ~HardwarePanel() override;

    // Red, Esc (Qt::WindowShortcut): add it to the main window and its
    // toolbar so it works wherever the focus is.
    QAction *emergencyStopAction() const { return m_estopAction; }

    bool isConnected() const;
    // The robot's hello since it connected; nullopt while not connected.
    const std::optional<Hello> &robotHello() const { return m_hello; }
    // True when the connected robot is the document's organism.
    bool organismMatches() const { return m_matches; }
    // The gait the robot holds as far as this panel knows.
    const std::optional<Gait> &robotGait() const { return m_robotGait; }
    // The last telemetry frame (state 0 before the first).
    const Telemetry &lastTelemetry() const { return m_telemetry; }
    QString statusText() const;
    QString gaitText() const; // "Current gait: …", and what the robot holds
    QString robotInfoText() const;
    QString organismCheckText() const;
    // "Robot state: running, gait time 3.2 s" from the last telemetry.
    QString robotStateText() const;
    TelemetryPlot *telemetryPlot() const { return m_plot; }
    RobotClient *client() const { return m_client; }
    SetpointStreamer *streamer() const { return m_streamer; }
    QComboBox *urlBox() const { return m_url; }
    QPushButton *connectButton() const { return m_connect; }
    QPushButton *pairButton() const { return m_pair; }
    QPushButton *pushButton() const { return m_push; }
    QPushButton *startButton() const { return m_start; }
    QPushButton *stopButton() const { return m_stop; }
    QProgressBar *pushProgress() const { return m_progress; }
    RobotResultButton *recordResultButton() const { return m_record; }
    // Trials measured by a pose source (trialbox.h).
    TrialBox *trialBox() const { return m_trialBox; }
    bool isSimulating() const;
    // "Adapt to failures on the robot" (hardwareadaptation.cpp): enabled
    // when the document has a gait library for its organism; while on,
    // Push uploads the library and turns the robot's switching on.
    QCheckBox *adaptToggle() const { return m_adapt; }
    bool isAdapting() const;
    // What the robot said it plays since its last switch ("" before one).
    QString switchText() const { return m_switchText; }
    int switchCount() const { return m_switchCount; }

public Q_SLOTS:
    void connectToRobot();          // the URL in the box
    void disconnectFromRobot();
    // Uploads the document's current gait (and simulates it for the plot).
    void pushCurrentGait();
    void startGait();
    void stopGait();
    void emergencyStop();
    // Asks for the pairing code the robot printed, then pairWith().
    void pairDialog();
    // Checks `code` with the connected robot (a signed auth-check) and, once
    // it holds, stores it for the robot's id so every later link is signed.
    void pairWith(const QString &code);
    // The toggle: on sends set-adaptation on (the next Push uploads the
    // library), off sends it off (the robot keeps the gait it plays).
    void setAdapting(bool on);

Q_SIGNALS:
    // Module id → what the robot says is wrong ("tracking", "disabled",
    // "clamped"); empty when none, on disconnect too. Only on change.
    void robotFaultsChanged(const std::map<int, QString> &faults);
    void connectionChanged(bool connected);
    // The robot's own diagnosis, forwarded for the Failures dock; cleared
    // when the link ends.
    void diagnosisReceived(const loco::Diagnosis &diagnosis);
    void diagnosisCleared();
    void statusChanged(const QString &text);

protected:
    void changeEvent(QEvent *event) override;

private:
    using Tone = HardwareStatusLine::Tone;
    static constexpr int kTelemetryHz = 25;         // enough for the plot and the fault column
    static constexpr int kFeedbackTelemetryHz = 50; // the feedback CPG reads the measured angles

    static QByteArray gaitBytes(const Gait &gait);  // what is uploaded: the gait file's JSON
    static std::string gaitSha(const QByteArray &bytes);
    static bool moving(std::uint8_t state);          // armed, running or streaming

    void setStatus(HardwareStatusLine::Message message, Tone tone = Tone::Normal);
    void reportPairing(); // after a hello: unpaired robot, or pairing missing
    // Connected, and the robot takes this studio's commands (not a keyed
    // robot this studio has not paired with): only then go push, start and stop.
    bool mayCommand() const;
    HardwareStatusLine::Message pairFirst() const;  // what a keyed robot wants before it obeys: Pair…
    HardwareStatusLine::Message wrongCode() const;  // the robot did not accept the pairing code
    void dropClient();
    void linkEnded();
    // `message`, after what the user must know of a link lost mid-gait.
    HardwareStatusLine::Message afterLostNote(HardwareStatusLine::Message message) const;
    void onHello(const Hello &hello);
    void onTelemetry(const Telemetry &telemetry);
    void onAcked(MessageType type);
    void onNacked(MessageType type, NackReason reason, const QString &message);
    void checkOrganism();
    void simulate(const PlayedScene &scene);
    void forgetDocumentRuns();
    void setFaults(std::map<int, QString> faults);
    void rememberUrl(const QString &url);
    void updateControls();
    void updateRobotState();
    void retranslate();
    // hardwareadaptation.cpp
    void setUpAdaptation(); // the toggle, under the push row
    void pushLibrary();
    void libraryPushed();   // after its upload was verified
    void onGaitSwitched(const GaitSwitched &event);
    void updateAdaptation();
    void retranslateAdaptation();

    StudioDocument *m_document;
    QSettings &m_settings;
    RobotClient *m_client = nullptr; // one per connection, ours
    SetpointStreamer *m_streamer = nullptr;
    std::unique_ptr<SignalsJob> m_simJob;

    QGroupBox *m_linkBox = nullptr;
    QLabel *m_urlLabel = nullptr;
    QComboBox *m_url = nullptr;
    QPushButton *m_connect = nullptr;
    QPushButton *m_pair = nullptr;
    HardwareStatusLine *m_status = nullptr;
    RobotInfoView *m_robotBox = nullptr;
    QGroupBox *m_gaitBox = nullptr;
    QLabel *m_gaitLabel = nullptr;
    QPushButton *m_push = nullptr;
    QProgressBar *m_progress = nullptr;
    QPushButton *m_start = nullptr;
    QPushButton *m_stop = nullptr;
    QToolButton *m_estopButton = nullptr;
    RobotResultButton *m_record = nullptr;
    TrialBox *m_trialBox = nullptr;
    QAction *m_estopAction = nullptr;
    TelemetryPlot *m_plot = nullptr;

    bool m_wanted = false;          // the user asked for the link
    bool m_linkUp = false;          // hello received, not lost since
    std::optional<Hello> m_hello;
    bool m_matches = false;
    bool m_uploading = false;
    bool m_startPending = false;
    // What the robot was last told, and when the link went down while a
    // gait was running (null otherwise): the user must learn both.
    QString m_lastTold;
    QDateTime m_lostAt;
    QString m_lostGait;
    bool m_estopPending = false;
    std::optional<LinkKey> m_pairing; // being checked with the robot, stored once acked // pressed while the link was down: sent on reconnect
    std::optional<Gait> m_pushing;  // the gait being uploaded
    QString m_pushingName;
    std::optional<Gait> m_robotGait;
    QString m_robotGaitName;
    Telemetry m_telemetry;
    std::map<int, QString> m_faults;
    QCheckBox *m_adapt = nullptr;
    std::optional<GaitLibrary> m_pushingLibrary; // being uploaded
    std::optional<GaitLibrary> m_robotLibrary;   // the robot holds it (as far as we know)
    QString m_switchText;
    int m_switchCount = 0;
};

} // namespace loco
