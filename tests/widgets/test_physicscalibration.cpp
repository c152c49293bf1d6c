// SPDX-License-Identifier: GPL-3.0-or-later
// A calibration applied to the document: the physics become the fitted
// ones in one undo step, the Optimizer dock's Physics group says where they
// came from while they are those, an edit ends that and its undo brings it
// back, and the project keeps the record.
#include "document/physicscalibration.h"
#include "document/studiodocument.h"
#include "hardware/calibratedialog.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "organism/gridfile.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTest>

using namespace loco;

namespace {

PhysicsCalibration calibration()
{
    PhysicsCalibration c;
    c.robot = QStringLiteral("robot-7");
    c.date = QStringLiteral("2026-12-24T12:00:00Z");
    c.physics.gain = 3.5;
    c.physics.friction = 0.6;
    c.physics.maxJointSpeed = 2.9;
    return c;
}

} // namespace

class TestPhysicsCalibration : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void labelFollowsTheCalibratedPhysicsThroughEditsAndUndo()
    {
        StudioDocument doc;
        const GridParseResult r = loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid");
        QVERIFY(r.ok());
        doc.setOrganism(r.organism);
        OptimizerPanel panel;
        panel.setDocument(&doc);
        panel.show();
        auto *label = panel.findChild<QLabel *>(QStringLiteral("calibrationLabel"));
        auto *friction = panel.findChild<QDoubleSpinBox *>(QStringLiteral("frictionSpin"));
        QVERIFY(label && friction);
        QVERIFY(!label->isVisibleTo(&panel));

        applyCalibration(doc, calibration());
        QCOMPARE(doc.settings().request.sim.gain, 3.5);
        QCOMPARE(doc.settings().request.sim.maxJointSpeed, 2.9);
        QVERIFY(doc.settings().physicsCalibrated());
        QVERIFY(label->isVisibleTo(&panel));
        QVERIFY2(label->text().contains(QStringLiteral("robot-7")), qPrintable(label->text()));
        QCOMPARE(friction->value(), 0.6);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Apply the calibration of robot-7"));

        // A manual change of a physics value: no longer the calibrated physics.
        friction->setValue(0.9);
        QCOMPARE(doc.settings().request.sim.friction, 0.9);
        QVERIFY(!doc.settings().physicsCalibrated());
        QVERIFY(!label->isVisibleTo(&panel));

        doc.undoStack()->undo(); // the friction edit
        QVERIFY(doc.settings().physicsCalibrated());
        QVERIFY(label->isVisibleTo(&panel));

        doc.undoStack()->undo(); // the calibration
        QCOMPARE(doc.settings().request.sim, SimConfig{});
        QVERIFY(!doc.settings().calibration);
        QVERIFY(!label->isVisibleTo(&panel));

        doc.undoStack()->redo();
        QVERIFY(label->isVisibleTo(&panel));
    }

    // Without a connected robot the dialog says so and changes nothing.
    void calibrateDialogNeedsAConnectedRobot()
    {
        StudioDocument doc;
        const GridParseResult r = loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid");
        QVERIFY(r.ok());
        doc.setOrganism(r.organism);
        CalibrateDialog dialog(&doc, nullptr);
        dialog.show();
        dialog.startButton()->click();
        QVERIFY2(dialog.statusLabel()->text().contains(QStringLiteral("Connect to a robot")),
                 qPrintable(dialog.statusLabel()->text()));
        QVERIFY(dialog.startButton()->isEnabled());
        QCOMPARE(dialog.progressBar()->value(), 0);
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void projectKeepsTheCalibration()
    {
        OptimizerSettings s;
        s.request.sim = calibration().physics;
        s.calibration = calibration();
        const auto back = OptimizerSettings::fromJson(s.toJson());
        QVERIFY(back);
        QVERIFY(*back == s);
        QVERIFY(back->physicsCalibrated());

        QJsonObject broken = s.toJson();
        QJsonObject c = broken.value(QStringLiteral("calibration")).toObject();
        c.insert(QStringLiteral("robot"), 7);
        broken.insert(QStringLiteral("calibration"), c);
        QString why;
        QVERIFY(!OptimizerSettings::fromJson(broken, &why));
        QCOMPARE(why, QStringLiteral("calibration.robot must be a string"));
    }
};

QTEST_MAIN(TestPhysicsCalibration)
#include "test_physicscalibration.moc"
