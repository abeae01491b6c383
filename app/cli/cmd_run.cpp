// spoonbot-cli run: connect to the robot (or "sim"), execute one move or one feeding cycle
// with a progress line on stderr, print a summary; Ctrl-C stops the robot.

#include "commandlist.h"
#include "cycleoptions.h"
#include "moveoptions.h"
#include "options.h"
#include "robotoption.h"

#include "cycle/planlimits.h"
#include "link/portdiscovery.h"
#include "link/robotlink.h"
#include "link/transportfactory.h"

#include <QCoreApplication>
#include <QSocketNotifier>
#include <QTextStream>
#include <QTimer>

#include <cmath>
#include <csignal>
#include <sys/socket.h>
#include <unistd.h>

namespace spoonbot::cli {

namespace {

//! Time the parking commands (PAUSE, CLEAR) get before the port closes [ms].
constexpr int kParkMs = 200;

//! Joint speed below which a plan's end counts as at rest [deg/s].
constexpr double kRestToleranceDegS = 1e-6;

int g_signalPipe[2] = {-1, -1};

void onSigint(int)
{
    const char byte = 1;
    [[maybe_unused]] const auto written = ::write(g_signalPipe[1], &byte, 1); // async-signal-safe
}

//! SIGINT → a byte on a socket → a stop request in the event loop.
class SigintStop
{
public:
    explicit SigintStop(std::function<void()> onInterrupt)
    {
        if (::socketpair(AF_UNIX, SOCK_STREAM, 0, g_signalPipe) != 0)
            return;
        m_notifier = std::make_unique<QSocketNotifier>(g_signalPipe[0], QSocketNotifier::Read);
        QObject::connect(m_notifier.get(), &QSocketNotifier::activated, [onInterrupt] {
            char byte = 0;
            [[maybe_unused]] const auto read = ::read(g_signalPipe[0], &byte, 1);
            onInterrupt();
        });
        std::signal(SIGINT, onSigint);
    }
    ~SigintStop()
    {
        std::signal(SIGINT, SIG_DFL);
        m_notifier.reset();
        for (int &fd : g_signalPipe) {
            if (fd >= 0)
                ::close(fd);
            fd = -1;
        }
    }

private:
    std::unique_ptr<QSocketNotifier> m_notifier;
};

//! What run must not stream, though a planner may make it: a plan shorter than one servo
//! period, one that does not start and end at rest (the arm holds still before and after),
//! or one beyond the robot's own limits (--vmax and the like change the plan, not the arm).
Status checkRunnable(const JointPlan &plan, const RobotModel &model)
{
    if (plan.durationS() < kMinDurationS) {
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("the plan takes %1 s; run needs at least one servo period (%2 s)")
                         .arg(plan.durationS(), 0, 'g', 6)
                         .arg(kMinDurationS)
                         .toStdString()};
    }
    // The segments' own ends: JointPlan::at reports rest at 0 and T whatever the motion does.
    const PlanSegment &first = plan.segments().front();
    const PlanSegment &last = plan.segments().back();
    for (const double tS : {0.0, plan.durationS()}) {
        const JointVector v = tS == 0.0 ? motionAt(first.motion, 0.0).v : motionAt(last.motion, last.durationS).v;
        for (int joint = 0; joint < kJointCount; ++joint) {
            if (std::abs(v[joint]) <= kRestToleranceDegS)
                continue;
            return Error{ErrorCode::Infeasible,
                         QStringLiteral("the plan %1 with joint %2 at %3 deg/s (t = %4 s); run needs a plan that "
                                        "starts and ends at rest")
                             .arg(tS == 0.0 ? QStringLiteral("starts") : QStringLiteral("ends"))
                             .arg(joint + 1)
                             .arg(v[joint], 0, 'g', 6)
                             .arg(tS, 0, 'g', 6)
                             .toStdString(),
                         joint};
        }
    }
    const std::vector<LimitViolation> violations = findLimitViolations(plan, model.limits);
    if (!violations.empty())
        return limitError(plan, violations.front(), "run streams only plans within the robot's limits");
    return Done{};
}

//! The move of the options, or the feeding cycle of --cycle: its first plan ends at the mouth
//! when the cycle waits for Done, and the second (retreat and return) follows. Each one is
//! checked by checkRunnable.
Result<std::vector<ExecutablePlan>> plansFromOptions(const QCommandLineParser &parser, const RobotModel &model)
{
    if (!parser.isSet(QStringLiteral("cycle"))) {
        const auto trajectory = planFromOptions(parser, parser.value(QStringLiteral("profile")), JointCheck::Robot);
        if (!trajectory)
            return trajectory.error();
        JointPlan move;
        move.append("move", *trajectory);
        if (const Status runnable = checkRunnable(move, model); !runnable)
            return runnable.error();
        return std::vector<ExecutablePlan>{toExecutablePlan(*trajectory)};
    }
    const Result<PosesFile> file = posesFromOptions(parser, QStringLiteral("cycle"));
    if (!file)
        return file.error();
    const Result<FeedingPlan> planned = FeedingCyclePlanner(model).plan(file->poses, file->parameters);
    if (!planned)
        return planned.error();
    std::vector<const JointPlan *> parts{&planned->plan};
    if (planned->afterContinue)
        parts.push_back(&*planned->afterContinue);
    std::vector<ExecutablePlan> plans;
    for (const JointPlan *plan : parts) {
        if (const Status runnable = checkRunnable(*plan, model); !runnable)
            return runnable.error();
        plans.push_back(sharedExecutablePlan(*plan));
    }
    return plans;
}

} // namespace

int runRun(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Execute one move (--from/--to) or one feeding cycle (--cycle FILE) on the robot: connect, stream, "
        "report progress on stderr, print a summary. A cycle that waits for Done at the mouth retreats when "
        "Enter is pressed (or stdin closes). Ctrl-C stops the robot."));
    parser.addOption({QStringLiteral("port"),
                      QStringLiteral("Serial port or pty path, or 'sim' (default: the first Arduino, else sim)."),
                      QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("profile"), QStringLiteral("Profile of the move (see plan --help)."),
                      QStringLiteral("NAME"), QStringLiteral("quintic")});
    addMoveOptions(parser);
    addCycleOptions(parser, QStringLiteral("cycle"));
    addRobotOption(parser);
    if (const auto exit = parseArguments(parser, arguments))
        return *exit;
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    const auto plans = plansFromOptions(parser, *model);
    if (!plans)
        return failInput(plans.error());
    std::size_t next = 0; // the plan to execute next
    const QString port = parser.isSet(QStringLiteral("port")) ? parser.value(QStringLiteral("port"))
                                                              : link::defaultPortName();

    QTextStream err(stderr);
    QTextStream out(stdout);
    link::RobotLink robot(link::defaultTransportFactory(fixedModel(*model)));
    int exitCode = kExitFailure;
    std::unique_ptr<QSocketNotifier> continueKey; // Enter = Done, while the cycle waits at the mouth
    bool interrupted = false;
    const auto finish = [&](int code) {
        exitCode = code;
        QTimer::singleShot(kParkMs, [&] {
            robot.disconnectFrom();
            QCoreApplication::exit(exitCode);
        });
    };

    QObject::connect(&robot, &link::RobotLink::connected, [&](const link::LinkInfo &info) {
        err << "connected to " << info.displayName << " (firmware " << info.firmwareVersion << ")\n";
        err.flush();
        if (!robot.execute((*plans)[next++]))
            finish(kExitBadInput); // the error was printed by errorOccurred
    });
    QObject::connect(&robot, &link::RobotLink::progress, [&](double executedS, double durationS, const QString &phase) {
        err << QStringLiteral("\r%1 %  %2 / %3 s  %4   ")
                   .arg(100.0 * executedS / durationS, 5, 'f', 1)
                   .arg(executedS, 0, 'f', 2)
                   .arg(durationS, 0, 'f', 2)
                   .arg(phase);
        err.flush();
    });
    QObject::connect(&robot, &link::RobotLink::errorOccurred, [&](const link::LinkError &error) {
        err << "\nspoonbot-cli: " << error.message << '\n';
        err.flush();
    });
    QObject::connect(&robot, &link::RobotLink::disconnected, [&](const QString &) {
        QCoreApplication::exit(exitCode);
    });
    QObject::connect(&robot, &link::RobotLink::stopped, [&] {
        err << (interrupted ? "\nstopped on Ctrl-C; the arm holds\n" : "\nstopped; the arm holds\n");
        finish(kExitFailure);
    });
    QObject::connect(&robot, &link::RobotLink::stateChanged, [&](link::LinkState state) {
        if (state == link::LinkState::Faulted)
            finish(kExitFailure);
    });
    QObject::connect(&robot, &link::RobotLink::finished, [&](const link::PlanSummary &s) {
        err << '\n';
        out << "duration_s: " << QString::number(s.durationS, 'f', 3) << '\n'
            << "setpoints: " << s.setpoints << '\n'
            << "max_tracking_error_deg: " << QString::number(s.maxTrackingErrorDeg, 'f', 3)
            << "   (firmware-commanded vs plan)\n"
            << "underruns: " << s.planUnderruns << '\n'
            << "naks: " << s.naks << '\n'
            << "reply_timeouts: " << s.replyTimeouts << '\n'
            << "resent_setpoints: " << s.resentSetpoints << '\n'
            << "crc_errors: " << s.crcErrors << '\n';
        out.flush();
        if (next == plans->size()) {
            finish(kExitOk);
            return;
        }
        err << "at the mouth: press Enter to retreat\n";
        err.flush();
        continueKey = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
        QObject::connect(continueKey.get(), &QSocketNotifier::activated, [&] {
            char line[256];
            [[maybe_unused]] const auto read = ::read(STDIN_FILENO, line, sizeof line); // a line, or EOF
            continueKey->setEnabled(false);
            if (!robot.execute((*plans)[next++]))
                finish(kExitBadInput);
        });
    });
    const SigintStop sigint([&] {
        interrupted = true;
        robot.stop();
        QTimer::singleShot(1000, [&] { finish(kExitFailure); }); // if no reply comes
    });

    robot.connectTo(port, *model);
    if (robot.state() == link::LinkState::Disconnected)
        return kExitFailure; // could not open: the error was printed
    return QCoreApplication::exec();
}

} // namespace spoonbot::cli
