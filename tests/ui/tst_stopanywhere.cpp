// STOP by real presses (delivered the way a window system delivers a person's click or touch)
// while something is open during a feed: a modal dialog, a message box, a file dialog, the
// Teach screen's New profile dialog, a menu, a combo list. The arm holds, a dialog stays open
// (nothing typed is lost), a popup closes. STOP acts on press; Clear stop is far from it.

#include "caregiver/caregiverscreen.h"
#include "common/testmain.h"
#include "feedhelpers.h"
#include "stopbar.h"
#include "teach/teachscreen.h"

#include <QComboBox>
#include <QDialog>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTimer>

using namespace spoonbot;
using session::SessionState;

class TestStopAnywhere : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_touch = QTest::createTouchDevice();
    }

    void stopHoldsTheArmWhileSomethingIsOpen_data()
    {
        QTest::addColumn<QString>("open");
        QTest::addColumn<bool>("touch");
        QTest::addColumn<bool>("staysOpen");
        QTest::newRow("modal dialog") << QStringLiteral("dialog") << false << true;
        QTest::newRow("modal dialog, touch") << QStringLiteral("dialog") << true << true;
        QTest::newRow("message box") << QStringLiteral("messagebox") << false << true;
        QTest::newRow("file dialog") << QStringLiteral("filedialog") << false << true;
        QTest::newRow("New profile dialog") << QStringLiteral("newprofile") << false << true;
        QTest::newRow("menu") << QStringLiteral("menu") << false << false;
        QTest::newRow("combo list") << QStringLiteral("combo") << false << false;
        QTest::newRow("combo list, touch") << QStringLiteral("combo") << true << false;
    }

    void stopHoldsTheArmWhileSomethingIsOpen()
    {
        QFETCH(QString, open);
        QFETCH(bool, touch);
        QFETCH(bool, staysOpen);
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        MainWindow *window = bench.window.get();
        QVERIFY(bench.connect());
        QTest::mouseClick(window->caregiver()->feedButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return test::shownStep(*window->caregiver()) == 1; }, test::kCycleBudgetMs));
        bench.run(500);
        QCOMPARE(bench.context.session().state(), SessionState::Moving);

        const QPoint stopAt = test::globalCenter(window->stopBar()->stopButton());
        SessionState whileOpen = SessionState::Moving;
        bool stayedOpen = false;
        // Runs while `opened` is on screen (inside its own event loop, for exec()).
        const auto pressStop = [&](QWidget *opened) {
            QVERIFY(QTest::qWaitForWindowExposed(opened));
            if (touch)
                test::tapOnScreen(m_touch, stopAt);
            else
                test::clickOnScreen(stopAt);
            whileOpen = bench.context.session().state();
            stayedOpen = opened->isVisible();
            opened->close();
        };
        const auto pressStopInModal = [&] {
            QTimer::singleShot(0, this, [&] { pressStop(QApplication::activeModalWidget()); });
        };
        if (open == QStringLiteral("dialog")) {
            QDialog dialog(window);
            dialog.resize(400, 300);
            pressStopInModal();
            dialog.exec();
        } else if (open == QStringLiteral("messagebox")) {
            QMessageBox box(QMessageBox::Question, QStringLiteral("Question"), QStringLiteral("Open while moving"),
                            QMessageBox::Ok | QMessageBox::Cancel, window);
            pressStopInModal();
            box.exec();
        } else if (open == QStringLiteral("filedialog")) {
            QFileDialog files(window, QStringLiteral("Export"), bench.profileDirectory());
            files.setOption(QFileDialog::DontUseNativeDialog);
            pressStopInModal();
            files.exec();
        } else if (open == QStringLiteral("newprofile")) {
            window->showScreen(window->teach());
            pressStopInModal();
            QTest::mouseClick(test::findNamed<QPushButton>(window->teach(), QStringLiteral("New profile")), Qt::LeftButton);
        } else if (open == QStringLiteral("menu")) {
            QMenu menu(window);
            menu.addAction(QStringLiteral("One"));
            menu.addAction(QStringLiteral("Two"));
            QTimer::singleShot(0, this, [&] { pressStop(&menu); });
            menu.exec(window->mapToGlobal(QPoint(600, 400)));
        } else {
            auto *speed = test::findNamed<QComboBox>(window->caregiver(), QStringLiteral("Speed"));
            speed->showPopup();
            QWidget *list = QApplication::activePopupWidget();
            QVERIFY(list);
            pressStop(list);
        }
        QCOMPARE(whileOpen, SessionState::Stopped);
        QCOMPARE(stayedOpen, staysOpen);
        QVERIFY(!QApplication::activePopupWidget());

        bench.run(1000); // the STOP reaches the firmware, the servos' own lag settles
        const JointVector held = bench.robot->actualDeg();
        QVERIFY(test::maxDistanceDeg(held, *bench.context.session().profile()->homeDeg) > 1.0); // it was on its way
        bench.run(3000);
        QVERIFY(test::maxDistanceDeg(bench.robot->actualDeg(), held) < 0.01);
        QCOMPARE(bench.context.session().state(), SessionState::Stopped);
        for (const QWindow *w : QGuiApplication::topLevelWindows())
            QVERIFY(!(w->isVisible() && w->type() == Qt::ToolTip)); // nothing left over STOP
    }

    void stopActsOnPressNotOnRelease()
    {
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        QPushButton *stop = bench.window->stopBar()->stopButton();
        QTest::mousePress(stop, Qt::LeftButton);
        QCOMPARE(bench.context.session().state(), SessionState::Stopped);
        QTest::mouseRelease(stop, Qt::LeftButton);
    }

    void clearStopIsFarFromStop_data()
    {
        QTest::addColumn<QSize>("windowSize");
        QTest::newRow("1024 x 600") << QSize(1024, 600);
        QTest::newRow("1280 x 800") << QSize(1280, 800);
    }

    void clearStopIsFarFromStop()
    {
        QFETCH(QSize, windowSize);
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        bench.window->resize(windowSize);
        QVERIFY(bench.connect());
        StopBar *bar = bench.window->stopBar();
        QPushButton *stop = bar->stopButton();
        test::clickOnScreen(test::globalCenter(stop));
        QCOMPARE(bench.context.session().state(), SessionState::Stopped);
        QVERIFY(bar->clearButton()->isVisible());

        const int gapPx = bar->clearButton()->mapToGlobal(QPoint(0, 0)).x() - stop->mapToGlobal(QPoint(stop->width(), 0)).x();
        QVERIFY2(gapPx >= stop->width(), qPrintable(QStringLiteral("Clear stop is %1 px from STOP").arg(gapPx)));
        // A second, hasty press just beside STOP does not clear it.
        test::clickOnScreen(stop->mapToGlobal(QPoint(stop->width() + 8, stop->height() / 2)));
        QCOMPARE(bench.context.session().state(), SessionState::Stopped);
        test::clickOnScreen(test::globalCenter(bar->clearButton()));
        QVERIFY(bench.runUntil([&] { return bench.context.session().state() == SessionState::Ready; }, 2000));
    }

private:
    QPointingDevice *m_touch = nullptr;
};

SPOONBOT_TEST_MAIN_GUI(TestStopAnywhere)
#include "tst_stopanywhere.moc"
