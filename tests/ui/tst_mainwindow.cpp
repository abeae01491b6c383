// The real main window on the stepped simulated robot, driven with QTest: Feed on a taught
// profile runs a whole cycle and the caregiver's steps advance to done; STOP (button, Esc,
// Esc inside a dialog) holds the arm and latches; Feed says why it cannot run; a corrupt
// profile file is reported and kept byte for byte; a run from the engineering screen shows
// its measured telemetry against the plan.

#include "caregiver/caregiverscreen.h"
#include "common/filesizelimit.h"
#include "common/testmain.h"
#include "core/session/sessionposes.h"
#include "engineering/engineeringscreen.h"
#include "engineering/measuredview.h"
#include "feedhelpers.h"
#include "guibench.h"
#include "protocol/protocol.h"
#include "stopbar.h"
#include "teach/teachscreen.h"
#include "view3d/armview3d.h"
#include "view3d/playbackbar.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QDialog>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>

using namespace spoonbot;
using namespace spoonbot::test;

class TestMainWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void feedRunsWholeCycleAndStepsAdvanceToDone_data()
    {
        QTest::addColumn<bool>("byKey");
        QTest::newRow("mouse click") << false;
        QTest::newRow("Space") << true;
    }

    void feedRunsWholeCycleAndStepsAdvanceToDone()
    {
        QFETCH(bool, byKey);
        QTemporaryDir dir;
        QVERIFY(installExample(dir.path()));
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        CaregiverScreen *screen = bench.window->caregiver();
        QCOMPARE(bench.window->stopBar()->profileText(), QStringLiteral("Example"));
        QVERIFY(!screen->feedButton()->isEnabled()); // not connected yet
        QVERIFY(bench.connect());
        QVERIFY(screen->feedButton()->isEnabled());
        QCOMPARE(screen->reasonLabel()->text(), QStringLiteral("Ready. Press Feed for bowl 1."));
        bench.run(300); // telemetry of the unpowered arm: the views show it resting at home
        QVERIFY(maxDistanceDeg(bench.window->armView()->pose(), bench.context.config().model().homeDeg) < 1e-9);
        QCOMPARE(shownStep(*screen), 0);
        const JointVector homeDeg = *bench.context.session().profile()->homeDeg;

        if (byKey) {
            screen->feedButton()->setFocus();
            QTest::keyClick(screen->feedButton(), Qt::Key_Space);
        } else {
            QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
        }
        QCOMPARE(bench.context.session().state(), session::SessionState::Moving);
        QVERIFY(!screen->feedButton()->isEnabled());
        QVERIFY(!bench.window->armView()->playbackBar()->isHidden()); // the 3D view got the cycle's plan

        std::vector<int> steps; // each step shown as "now", in order, without repeats
        int lastProgress = 0;
        bool progressMonotonic = true;
        const bool finished = bench.runUntil(
            [&] {
                const int now = shownStep(*screen);
                if (now != 0 && (steps.empty() || now != steps.back()))
                    steps.push_back(now);
                progressMonotonic = progressMonotonic && screen->progressBar()->value() >= lastProgress;
                lastProgress = screen->progressBar()->value();
                return now == kStepCount + 1;
            },
            kCycleBudgetMs);
        QVERIFY(finished);
        QCOMPARE(steps, (std::vector<int>{1, 2, 3, 4, 5, 6}));
        QVERIFY(progressMonotonic);
        QCOMPARE(screen->progressBar()->value(), screen->progressBar()->maximum());
        QCOMPARE(bench.context.session().state(), session::SessionState::Ready);
        QVERIFY(screen->feedButton()->isEnabled());
        QCOMPARE(bench.window->stopBar()->stateText(), QStringLiteral("Ready"));
        bench.run(500); // the lagging servos settle
        QVERIFY(maxDistanceDeg(bench.robot->actualDeg(), homeDeg) < 0.1);
        QVERIFY(maxDistanceDeg(bench.window->armView()->pose(), homeDeg) < 0.05); // the live view followed
    }

    void stopHoldsTheArmAndLatches_data()
    {
        QTest::addColumn<QString>("how");
        QTest::newRow("STOP button") << QStringLiteral("button");
        QTest::newRow("Esc") << QStringLiteral("esc");
        QTest::newRow("Esc in a message box") << QStringLiteral("messagebox");
        QTest::newRow("Esc in a dialog's text field") << QStringLiteral("dialog");
    }

    void stopHoldsTheArmAndLatches()
    {
        QFETCH(QString, how);
        QTemporaryDir dir;
        QVERIFY(installExample(dir.path()));
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        CaregiverScreen *screen = bench.window->caregiver();
        StopBar *bar = bench.window->stopBar();
        QVERIFY(bench.connect());
        QVERIFY(!bar->clearButton()->isVisible());
        QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return shownStep(*screen) == 3; }, kCycleBudgetMs)); // on the way to the mouth
        bench.run(300);

        QMessageBox box(QMessageBox::Question, QStringLiteral("Question"), QStringLiteral("Open while moving"),
                        QMessageBox::Ok | QMessageBox::Cancel, bench.window.get());
        QDialog dialog(bench.window.get());
        auto *field = new QLineEdit(&dialog);
        (new QVBoxLayout(&dialog))->addWidget(field);
        if (how == QStringLiteral("button")) {
            QTest::mouseClick(bar->stopButton(), Qt::LeftButton);
        } else if (how == QStringLiteral("esc")) {
            QTest::keyClick(screen, Qt::Key_Escape);
        } else if (how == QStringLiteral("messagebox")) {
            box.setModal(true);
            box.show();
            QVERIFY(QTest::qWaitForWindowExposed(&box));
            QTest::keyClick(&box, Qt::Key_Escape);
            QVERIFY(box.isVisible()); // Esc is STOP, it did not dismiss the box
        } else {
            dialog.setModal(true);
            dialog.show();
            QVERIFY(QTest::qWaitForWindowExposed(&dialog));
            field->setFocus();
            QTest::keyClick(field, Qt::Key_Escape);
            QVERIFY(dialog.isVisible());
        }
        QCOMPARE(bench.context.session().state(), session::SessionState::Stopped);
        box.hide();
        dialog.hide();

        bench.run(1000); // the STOP reaches the firmware, the servos' own lag settles
        const JointVector held = bench.robot->actualDeg();
        QVERIFY(maxDistanceDeg(held, *bench.context.session().profile()->homeDeg) > 1.0); // it was on its way
        bench.run(3000);
        QVERIFY(maxDistanceDeg(bench.robot->actualDeg(), held) < 0.01);
        QVERIFY(bar->stateText().startsWith(QStringLiteral("STOPPED")));
        QVERIFY(bar->clearButton()->isVisible());
        QVERIFY(!screen->feedButton()->isEnabled());
        QCOMPARE(screen->reasonLabel()->text(), QStringLiteral("Stopped. Press Clear stop when it is safe."));
        QTest::keyClick(screen, Qt::Key_Space); // Feed does nothing while latched
        QCOMPARE(bench.context.session().state(), session::SessionState::Stopped);

        QTest::mouseClick(bar->clearButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return bench.context.session().state() == session::SessionState::Ready; }, 2000));
        QVERIFY(!screen->feedButton()->isVisible()); // the way back comes first (tst_recovery)
        QVERIFY(!bar->clearButton()->isVisible());
        QVERIFY(maxDistanceDeg(bench.robot->actualDeg(), held) < 0.01); // clearing does not move it
    }

    void feedSaysWhyWhenUntaught_data()
    {
        QTest::addColumn<bool>("withProfile");
        QTest::addColumn<QString>("reason");
        QTest::newRow("untaught profile") << true << "Not taught yet: home, bowl 1, mouth. Teach it on the Teach screen.";
        QTest::newRow("no profile") << false << "Choose or create a user profile on the Teach screen.";
    }
    void feedSaysWhyWhenUntaught()
    {
        QFETCH(bool, withProfile);
        QFETCH(QString, reason);
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        if (withProfile)
            QVERIFY(bench.context.profiles().create(QStringLiteral("Ben")).ok());
        QVERIFY(bench.showWindow());
        CaregiverScreen *screen = bench.window->caregiver();
        QCOMPARE(screen->reasonLabel()->text(),
                 QStringLiteral("The robot is not connected. Choose it on the Settings screen."));
        QVERIFY(bench.connect());
        QVERIFY(!screen->feedButton()->isEnabled());
        QCOMPARE(screen->reasonLabel()->text(), reason);
        QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
        QTest::keyClick(screen, Qt::Key_Space);
        bench.run(100);
        QCOMPARE(bench.context.session().state(), session::SessionState::Ready);
        QCOMPARE(bench.context.link().state(), link::LinkState::Ready); // nothing was sent
        if (!withProfile)
            return;
        QCOMPARE(screen->bowlButton(0)->text(), QStringLiteral("Bowl 1\n(not taught)"));
        QTest::mouseClick(screen->bowlButton(2), Qt::LeftButton);
        QCOMPARE(screen->reasonLabel()->text(),
                 QStringLiteral("Not taught yet: home, bowl 3, mouth. Teach it on the Teach screen."));
    }

    void engineeringRunShowsMeasuredTelemetry()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        EngineeringScreen *engineering = bench.window->engineering();
        bench.window->showScreen(engineering);
        const QString before = engineering->measuredView().summaryText(); // no run yet

        // The Table VII move (joint 5, -101 -> 0.5 deg in 6 s), cubic, run from the screen.
        auto *curve = findNamed<QComboBox>(engineering, QStringLiteral("Curve to run on the robot"));
        const int cubic = curve->findText(QStringLiteral("cubic"), Qt::MatchContains);
        QVERIFY(cubic >= 0);
        curve->setCurrentIndex(cubic);
        QTest::mouseClick(findNamed<QPushButton>(engineering, QStringLiteral("Run the chosen curve on the robot")),
                          Qt::LeftButton);
        QVERIFY(bench.context.recorder().recording());
        QVERIFY(bench.runUntil([&] { return engineering->measuredView().summaryText() != before; }, 10000));
        QVERIFY(engineering->measuredView().isVisible());

        const QString summary = engineering->measuredView().summaryText();
        const QRegularExpressionMatch m = QRegularExpression(
            QStringLiteral("^(\\d+) samples over 6.00 s\\. Largest setpoint deviation from the plan: ([0-9.]+)° "
                           "\\(J\\d\\)\\..* IMU: largest deviation from 1 g is ([0-9.]+) m/s²"))
                                                  .match(summary);
        QVERIFY2(m.hasMatch(), qPrintable(summary));
        const int statusMs = bench.context.link().info().servoPeriodMs * proto::kStatusIntervalTicks;
        QVERIFY2(m.captured(1).toInt() >= 6000 / statusMs, qPrintable(summary)); // a sample per STATUS
        QVERIFY2(m.captured(2).toDouble() < 0.1, qPrintable(summary));  // setpoints are the plan
        // mg became m/s²: raw mg would deviate by ~990, a missing IMU by 9.81. (The servos' jump
        // to the start pose, -90 -> -101 deg on J5, shakes the spoon by a few m/s².)
        QVERIFY2(m.captured(3).toDouble() < 9.0, qPrintable(summary));
    }

    void everyScreenFitsA1280x800Display()
    {
        QTemporaryDir dir;
        QVERIFY(installExample(dir.path()));
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        QTabWidget *tabs = bench.window->tabs();
        QString pages;
        for (int i = 0; i < tabs->count(); ++i) {
            const QSize page = tabs->widget(i)->minimumSizeHint();
            pages += QStringLiteral(" %1 %2 x %3;").arg(tabs->tabText(i)).arg(page.width()).arg(page.height());
        }
        // The tab widget is as large as its largest page needs.
        const QSize needed = bench.window->minimumSizeHint();
        QVERIFY2(needed.width() <= 1280 && needed.height() <= 800,
                 qPrintable(QStringLiteral("the window needs %1 x %2 px; pages:%3").arg(needed.width()).arg(needed.height()).arg(pages)));
    }

    void corruptProfileIsReportedAndKept()
    {
        QTemporaryDir dir;
        const QByteArray corrupt = "{ \"schema_version\": 1, \"home\": { \"joints_deg\": [90, 90, 0";
        const QString path = dir.path() + QStringLiteral("/Carla.json");
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(corrupt);
        }
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        TeachScreen *teach = bench.window->teach();
        const QString said = teach->messageLabel()->text();
        QVERIFY2(said.contains(QStringLiteral("\"Carla\" could not be read")), qPrintable(said));
        QVERIFY2(said.contains(QStringLiteral("kept")), qPrintable(said));
        QVERIFY2(said.contains(path), qPrintable(said));
        QVERIFY(!bench.context.session().profile().has_value());
        QCOMPARE(bench.window->stopBar()->profileText(), QStringLiteral("none chosen"));
        QVERIFY(!bench.window->caregiver()->feedButton()->isEnabled());

        // Teaching into it is refused; the file stays as it was.
        bench.window->showScreen(teach);
        QTest::mouseClick(teach->saveHomeButton(), Qt::LeftButton);
        QVERIFY(teach->messageLabel()->text().startsWith(QStringLiteral("Choose or create")));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), corrupt);
    }

    void caregiverEditOnAFullDiskSaysNotSaved()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.context.profiles().save(test::taughtProfile(QStringLiteral("Dora"))).ok());
        QVERIFY(bench.showWindow());
        bench.window->showScreen(bench.window->caregiver());
        const QString path = bench.context.profiles().pathOf(QStringLiteral("Dora"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray onDisk = file.readAll();
        file.close();

        QComboBox *speed = nullptr;
        for (QComboBox *combo : bench.window->caregiver()->findChildren<QComboBox *>())
            speed = combo->accessibleName() == QLatin1String("Speed") ? combo : speed;
        QVERIFY(speed);
        {
            const test::FileSizeLimit fullDisk(64); // a profile file is ~2 KiB
            QVERIFY(fullDisk.active());
            // Arrow keys on the Feed screen choose bowls; a speed is chosen from the open list.
            speed->showPopup();
            QTest::keyClick(speed->view(), Qt::Key_Down);
            QTest::keyClick(speed->view(), Qt::Key_Return);
        }
        QCOMPARE(bench.window->stopBar()->profileText(), QStringLiteral("Dora (not saved: the disk is full)"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), onDisk);
    }
};

SPOONBOT_TEST_MAIN_GUI(TestMainWindow)
#include "tst_mainwindow.moc"
