// The teach screen of the real main window on the stepped simulated robot: poses typed into
// the joint spin boxes move the arm, the save buttons store them in the profile file, and a
// fresh window on the same folder reads the profile back and can feed from it. An arrow key
// jogs one step when tapped and holds on while it repeats.

#include "caregiver/caregiverscreen.h"
#include "common/filesizelimit.h"
#include "common/testmain.h"
#include "core/session/sessionposes.h"
#include "guibench.h"
#include "teach/jogpanel.h"
#include "teach/teachscreen.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>

using namespace spoonbot;

namespace {

//! Emulated time one gentle teach move needs at most [ms].
constexpr int kMoveBudgetMs = 30000;

double maxDistanceDeg(const JointVector &a, const JointVector &b) { return (a - b).cwiseAbs().maxCoeff(); }

//! Types `value` into a spin box as a user would, and confirms with Enter.
void type(QAbstractSpinBox *spin, double value)
{
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QString::number(value));
    QTest::keyClick(spin, Qt::Key_Return);
}

//! Types every joint of `targetDeg` and runs the robot until the arm is there.
bool jogTo(test::GuiBench &bench, const JointVector &targetDeg)
{
    JogPanel *jog = bench.window->teach()->jogPanel();
    for (int j = 0; j < kJointCount; ++j)
        type(jog->jointSpin(j), targetDeg[j]);
    return bench.runUntil(
        [&] {
            return bench.context.session().state() == session::SessionState::Ready
                   && maxDistanceDeg(bench.robot->actualDeg(), targetDeg) < 0.05;
        },
        kMoveBudgetMs);
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestTeach : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void teachingSavesAndReloadsTheProfile()
    {
        QTemporaryDir dir;
        const session::UserProfile poses = test::taughtProfile();
        {
            test::GuiBench bench(dir.path());
            QVERIFY(bench.context.profiles().create(QStringLiteral("Dora")).ok());
            QVERIFY(bench.showWindow());
            QVERIFY(bench.connect());
            TeachScreen *teach = bench.window->teach();
            bench.window->showScreen(teach);
            QCOMPARE(teach->profileCombo()->currentText(), QStringLiteral("Dora"));

            QVERIFY(jogTo(bench, *poses.homeDeg));
            QTest::mouseClick(teach->saveHomeButton(), Qt::LeftButton);
            QCOMPARE(teach->messageLabel()->text(), QStringLiteral("Saved as home."));

            QVERIFY(jogTo(bench, *poses.bowls[1].above.jointsDeg));
            type(teach->bowlSpin(), 2);
            type(teach->dipSpin(), 25.0);
            QTest::mouseClick(teach->saveBowlButton(), Qt::LeftButton);
            QCOMPARE(teach->messageLabel()->text(), QStringLiteral("Saved as bowl 2."));

            QVERIFY(jogTo(bench, *poses.mouthDeg));
            QTest::mouseClick(teach->saveMouthButton(), Qt::LeftButton);
            QCOMPARE(teach->messageLabel()->text(), QStringLiteral("Saved as mouth."));
        }

        // A new window on the same folder: the profile comes back as taught.
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        const std::optional<session::UserProfile> &loaded = bench.context.session().profile();
        QVERIFY(loaded.has_value());
        QCOMPARE(loaded->name, QStringLiteral("Dora"));
        QVERIFY(maxDistanceDeg(*loaded->homeDeg, *poses.homeDeg) < 1e-9);
        QVERIFY(maxDistanceDeg(*loaded->bowls[1].above.jointsDeg, *poses.bowls[1].above.jointsDeg) < 1e-9);
        QVERIFY(maxDistanceDeg(*loaded->mouthDeg, *poses.mouthDeg) < 1e-9);
        QCOMPARE(loaded->bowls[1].dipDepthMm, 25.0);
        QVERIFY(!loaded->bowlTaught(0));

        CaregiverScreen *screen = bench.window->caregiver();
        QCOMPARE(screen->bowlButton(0)->text(), QStringLiteral("Bowl 1\n(not taught)"));
        QCOMPARE(screen->bowlButton(1)->text(), QStringLiteral("Bowl 2"));
        QVERIFY(bench.connect());
        QTest::mouseClick(screen->bowlButton(1), Qt::LeftButton);
        QVERIFY(screen->feedButton()->isEnabled());
        QCOMPARE(screen->reasonLabel()->text(), QStringLiteral("Ready. Press Feed for bowl 2."));
    }

    // An arrow key: a tap is one chosen step; held (its auto-repeats), the spoon steps on
    // until the release, or until the repeats stop without one (the deadman).
    void arrowKeyStepsAndHoldsUntilRelease()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.context.profiles().create(QStringLiteral("Dora")).ok());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        bench.window->showScreen(bench.window->teach());
        QVERIFY(jogTo(bench, *test::taughtProfile().mouthDeg));
        JogPanel *jog = bench.window->teach()->jogPanel();
        QPushButton *up = jog->spoonButton(session::JogDirection::Up);
        QSignalSpy targets(jog, &JogPanel::targetChanged);
        const auto key = [&](QEvent::Type type, bool autoRepeat) {
            QKeyEvent event(type, Qt::Key_Up, Qt::NoModifier, QString(), autoRepeat);
            QCoreApplication::sendEvent(up, &event);
        };
        key(QEvent::KeyPress, false);
        key(QEvent::KeyRelease, false);
        QCOMPARE(targets.count(), 1); // a tap: one step
        QVERIFY(!jog->holdJog().holding());
        QVERIFY(bench.runUntil([&] { return bench.context.session().state() == session::SessionState::Ready; }, kMoveBudgetMs));

        key(QEvent::KeyPress, false);
        key(QEvent::KeyPress, true); // the first auto-repeat: a hold
        QVERIFY(jog->holdJog().holding());
        QCOMPARE(targets.count(), 3);
        key(QEvent::KeyRelease, true); // X11 pairs each repeat with a release: not the end
        QVERIFY(jog->holdJog().holding());
        key(QEvent::KeyRelease, false);
        QVERIFY(!jog->holdJog().holding());
        QVERIFY(!bench.context.session().moveQueued());

        key(QEvent::KeyPress, false);
        key(QEvent::KeyPress, true);
        QVERIFY(jog->holdJog().holding());
        // No more repeats and no release: the deadman ends the hold on its own.
        QTRY_VERIFY_WITH_TIMEOUT(!jog->holdJog().holding(), 5000);
        QVERIFY(!bench.context.session().moveQueued());
    }

    void saveOnAFullDiskTellsTheCaregiverAndKeepsThePoses_data()
    {
        QTest::addColumn<QString>("slot");
        QTest::addColumn<QString>("message");
        QTest::newRow("home") << "home" << "The home pose was not saved: the disk is full. The previous poses are kept.";
        QTest::newRow("bowl") << "bowl" << "The bowl 1 pose was not saved: the disk is full. The previous poses are kept.";
    }

    void saveOnAFullDiskTellsTheCaregiverAndKeepsThePoses()
    {
        QFETCH(QString, slot);
        QFETCH(QString, message);
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        session::UserProfile before = test::taughtProfile(QStringLiteral("Dora"));
        before.bowls[0].above.jointsDeg.reset();
        QVERIFY(bench.context.profiles().save(before).ok());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        TeachScreen *teach = bench.window->teach();
        bench.window->showScreen(teach);
        const QString path = bench.context.profiles().pathOf(QStringLiteral("Dora"));
        const QByteArray onDisk = readAll(path);

        QVERIFY(jogTo(bench, *test::taughtProfile().bowls[0].above.jointsDeg));
        {
            const test::FileSizeLimit fullDisk(64); // a profile file is ~2 KiB
            QVERIFY(fullDisk.active());
            QTest::mouseClick(slot == QLatin1String("home") ? teach->saveHomeButton() : teach->saveBowlButton(),
                              Qt::LeftButton);
        }
        QCOMPARE(teach->messageLabel()->text(), message);
        QCOMPARE(readAll(path), onDisk);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("Dora.json")});
        const std::optional<session::UserProfile> &shown = bench.context.session().profile();
        QVERIFY(shown.has_value());
        QVERIFY(maxDistanceDeg(*shown->homeDeg, *before.homeDeg) < 1e-9);
        QVERIFY(!shown->bowlTaught(0));
    }
};

SPOONBOT_TEST_MAIN_GUI(TestTeach)
#include "tst_teach.moc"
