#pragma once
// The real application context and main window on a simulated robot stepped on an emulated
// clock (like tests/core/link/simbench.h): deterministic, and faster than real time. Profiles
// live in a temporary directory; QStandardPaths must be in test mode (initTestCase).

#include "common/steppedrun.h"
#include "sim/simulatedrobot.h"
#include "sim/virtualtransport.h"
#include "mainwindow.h"
#include "robot/robotconfig.h"
#include "session/appcontext.h"

#include <QApplication>
#include <QTest>

#include <functional>
#include <memory>

namespace spoonbot::test {

class GuiBench : public SteppedRun<GuiBench>
{
public:
    explicit GuiBench(const QString &profileDirectory)
        : context([this](const QString &) { return std::make_unique<sim::VirtualTransport>(robot); },
                  profileDirectory)
        , robot(std::make_shared<sim::SimulatedRobot>(context.config().source()))
    {
        context.link().setClock([this] { return static_cast<qint64>(robot->nowMs()); });
    }

    //! Builds and shows the main window (after the test has put profile files in place).
    bool showWindow()
    {
        window = std::make_unique<MainWindow>(context);
        window->resize(1280, 800);
        window->show();
        return QTest::qWaitForWindowExposed(window.get());
    }

    bool connect()
    {
        context.connectTo(QStringLiteral("sim"));
        return runUntil([this] { return context.link().state() == link::LinkState::Ready; }, 6000);
    }

    session::AppContext context;
    //! Follows the context's robot model, as the application's simulated robot does.
    std::shared_ptr<sim::SimulatedRobot> robot;
    std::unique_ptr<MainWindow> window;

private:
    friend class SteppedRun<GuiBench>;
    void stepMs()
    {
        robot->advanceMs(1);
        QCoreApplication::processEvents();
        context.link().service();
        QCoreApplication::processEvents();
    }
};

} // namespace spoonbot::test
