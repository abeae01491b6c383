// The settings screen's robot configuration: the DH table shows the paper's Table II, an
// edit is validated (validateRobotModel), applied, saved and read back; a cell that is not a
// number or a non-finite value is refused with the cell named and the model left as it was.

#include "common/testmain.h"
#include "settings/modeltable.h"
#include "settings/settingsscreen.h"

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QStandardPaths>

using namespace spoonbot;

namespace {

QPushButton *buttonNamed(QWidget *root, const QString &accessibleName)
{
    for (QPushButton *b : root->findChildren<QPushButton *>()) {
        if (b->accessibleName() == accessibleName)
            return b;
    }
    return nullptr;
}

QPushButton *applyButton(SettingsScreen &screen)
{
    return buttonNamed(&screen, QStringLiteral("Check and apply the robot configuration"));
}

} // namespace

class TestSettings : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QFile::remove(SettingsScreen::robotFilePath()); }

    void dhTableShowsTableII()
    {
        session::AppContext context;
        SettingsScreen screen(context);
        ModelTable *dh = screen.dhTable();
        QCOMPARE(dh->rowCount(), kJointCount);
        QCOMPARE(dh->columnCount(), 4);
        QCOMPARE(dh->horizontalHeaderItem(0)->text(), QStringLiteral("a [mm]"));
        const QStringList a{"0", "140", "120", "100", "80"};
        for (int j = 0; j < kJointCount; ++j)
            QCOMPARE(dh->item(j, 0)->text(), a[j]);
        QCOMPARE(dh->item(0, 1)->text(), QStringLiteral("-90"));
        QCOMPARE(dh->item(0, 2)->text(), QStringLiteral("50"));
    }

    void flashFirmwareRefusesTheSimulatedRobot()
    {
        session::AppContext context;
        SettingsScreen screen(context);
        screen.portCombo()->setEditText(QStringLiteral("sim"));
        QTest::mouseClick(screen.flashButton(), Qt::LeftButton);
        QVERIFY(screen.messageLabel()->text().contains(QStringLiteral("needs no firmware")));
        QVERIFY(screen.flashButton()->isEnabled());
    }

    void flashFirmwareReportsWhyItCouldNot()
    {
        // No board behind the port: whatever is missing first (avrdude, the shipped .hex, the
        // port), the screen says so and offers the button again; it never claims success.
        session::AppContext context;
        SettingsScreen screen(context);
        screen.portCombo()->setEditText(QStringLiteral("/dev/spoonbot-test-no-such-port"));
        QTest::mouseClick(screen.flashButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(screen.flashButton()->isEnabled(), 30000);
        const QString message = screen.messageLabel()->text();
        QVERIFY2(!message.isEmpty() && !message.contains(QStringLiteral("Firmware written")), qPrintable(message));
    }

    void dhEditIsAppliedSavedAndReadBack()
    {
        session::AppContext context;
        SettingsScreen screen(context);
        screen.dhTable()->item(1, 0)->setText(QStringLiteral("150.5"));
        screen.dhTable()->item(4, 3)->setText(QStringLiteral(" 2.25 "));
        QTest::mouseClick(applyButton(screen), Qt::LeftButton);
        QVERIFY2(screen.messageLabel()->text().startsWith(QStringLiteral("Applied")), qPrintable(screen.messageLabel()->text()));
        QCOMPARE(context.config().model().dh[1].aMm, 150.5);
        QCOMPARE(context.config().model().dh[4].thetaOffsetDeg, 2.25);
        QCOMPARE(context.config().model().dh[2].aMm, 120.0); // untouched cells stay exact

        session::AppContext restarted;
        QVERIFY(restarted.config().load(SettingsScreen::robotFilePath()).ok());
        QCOMPARE(restarted.config().model().dh[1].aMm, 150.5);
        SettingsScreen again(restarted);
        QCOMPARE(again.dhTable()->item(1, 0)->text(), QStringLiteral("150.5"));

        QTest::mouseClick(buttonNamed(&again, QStringLiteral("Restore the default robot configuration")), Qt::LeftButton);
        QCOMPARE(again.dhTable()->item(1, 0)->text(), QStringLiteral("140"));
        QVERIFY(!QFile::exists(SettingsScreen::robotFilePath()));
    }

    void badCellsAreRefused_data()
    {
        QTest::addColumn<bool>("dh");
        QTest::addColumn<int>("row");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message");
        QTest::newRow("DH a not a number") << true << 1 << 0 << "14O"
                                           << "Not applied: Joint 2, a [mm]: \"14O\" is not a number.";
        QTest::newRow("DH alpha empty") << true << 3 << 1 << ""
                                        << "Not applied: Joint 4, α [°]: \"\" is not a number.";
        QTest::newRow("DH d infinite") << true << 0 << 2 << "inf" << "joints[0].dh.d_mm is inf";
        QTest::newRow("limit min above max") << false << 2 << 0 << "100" << "joints[2].limits.min_deg is 100 deg";
    }

    void badCellsAreRefused()
    {
        QFETCH(bool, dh);
        QFETCH(int, row);
        QFETCH(int, column);
        QFETCH(QString, text);
        QFETCH(QString, message);
        session::AppContext context;
        SettingsScreen screen(context);
        const RobotModel before = context.config().model();
        ModelTable *table = dh ? screen.dhTable() : screen.jointTable();
        table->item(row, column)->setText(text);
        QVERIFY(!screen.applyTable());
        QVERIFY2(screen.messageLabel()->text().contains(message), qPrintable(screen.messageLabel()->text()));
        for (int j = 0; j < kJointCount; ++j) {
            const auto at = static_cast<std::size_t>(j);
            QCOMPARE(context.config().model().dh[at].dMm, before.dh[at].dMm);
            QCOMPARE(context.config().model().dh[at].aMm, before.dh[at].aMm);
            QCOMPARE(context.config().model().limits[at].minDeg, before.limits[at].minDeg);
        }
        QVERIFY(!QFile::exists(SettingsScreen::robotFilePath()));
    }
};

SPOONBOT_TEST_MAIN_GUI(TestSettings)
#include "tst_settings.moc"
