#pragma once
// A RobotLink wired to a SimulatedRobot on one emulated clock, stepped 1 ms at a time:
// deterministic and faster than real time. An optional wrapper puts a fault injector
// between the two.

#include "common/steppedrun.h"
#include "link/robotlink.h"
#include "sim/simulatedrobot.h"
#include "sim/virtualtransport.h"
#include "robot/robotconfig.h"

#include <QCoreApplication>
#include <QTest>

#include <functional>
#include <memory>

namespace spoonbot::test {

class SimBench : public SteppedRun<SimBench>
{
public:
    using Wrapper = std::function<std::unique_ptr<link::Transport>(std::unique_ptr<link::Transport>)>;

    explicit SimBench(Wrapper wrapper = {})
        : m_wrapper(std::move(wrapper)),
          link([this](const QString &) -> std::unique_ptr<link::Transport> {
              auto port = std::make_unique<sim::VirtualTransport>(robot);
              return m_wrapper ? m_wrapper(std::move(port)) : std::move(port);
          })
    {
        link.setClock([this] { return static_cast<qint64>(robot->nowMs()); });
    }

    bool connect()
    {
        link.connectTo(QStringLiteral("sim"), model);
        return runUntil([this] { return link.state() == link::LinkState::Ready; }, 6000);
    }

    std::function<void()> everyMs; //!< e.g. a fault injector's pump

    RobotModel model = defaultRobotModel();
    std::shared_ptr<sim::SimulatedRobot> robot = std::make_shared<sim::SimulatedRobot>(model);

private:
    friend class SteppedRun<SimBench>;
    void stepMs()
    {
        robot->advanceMs(1);
        QCoreApplication::processEvents();
        if (everyMs)
            everyMs();
        link.service();
        QCoreApplication::processEvents();
    }

    Wrapper m_wrapper;

public:
    link::RobotLink link;
};

} // namespace spoonbot::test

// Readable QCOMPARE failures for the link's enums.
namespace QTest {
template <>
inline char *toString(const spoonbot::link::LinkState &state)
{
    return qstrdup(spoonbot::link::stateName(state).toLatin1().constData());
}
template <>
inline char *toString(const spoonbot::link::LinkErrorKind &kind)
{
    return qstrdup(QByteArray::number(static_cast<int>(kind)).constData());
}
template <>
inline char *toString(const proto::State &state)
{
    return qstrdup(QByteArray::number(static_cast<int>(state)).constData());
}
} // namespace QTest
