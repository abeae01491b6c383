// spoonbot-cli run: connect to the robot (or "sim"), execute one move or one feeding cycle
// with a progress line on stderr, print a summary; Ctrl-C stops the robot.

#include "commandlist.h"
#include "cycleoptions.h"
#include "moveoptions.h"
#include "options.h"
#include "robotoption.h"

#include "link/motiongate.h"
#include "ports/portdiscovery.h"
#include "link/robotlink.h"
#include "sim/transportfactory.h"
#include "session/feedingsession.h"

#include <QCoreApplication>
#include <QSocketNotifier>
#include <QTextStream>
#include <QTimer>

#include <csignal>
#include <optional>
#include <sys/socket.h>
#include <unistd.h>

namespace spoonbot::cli {

namespace {

//! Time the parking commands (PAUSE, CLEAR) get before the port closes [ms].
constexpr int kParkMs = 200;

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

//! What run streams: one move, or a feeding cycle (its first plan ends at the mouth when the
//! cycle waits for Done; the retreat follows).
struct RunRequest
{
    std::optional<ExecutablePlan> move;
    std::optional<FeedingPlan> cycle;
};

//! The link's own gate, before connecting: where the arm holds is not known yet, so the start
//! is checked once connected (--vmax and the like change the plan, never the arm's limits).
VoidResult checkRunnable(const ExecutablePlan &plan, const RobotModel &model)
{
    MotionGate gate;
    gate.periodS = proto::kServoPeriodMs / 1000.0;
    gate.limits = model.limits;
    const auto passed = passGate(plan, gate);
    if (!passed)
        return passed.error();
    return Done{};
}

//! The move of the options, or the feeding cycle of --cycle, each part checked by checkRunnable.
Result<RunRequest> requestFromOptions(const QCommandLineParser &parser, const RobotModel &model)
{
    RunRequest request;
    if (!parser.isSet(QStringLiteral("cycle"))) {
        const auto trajectory = planFromOptions(parser, parser.value(QStringLiteral("profile")), JointCheck::Robot);
        if (!trajectory)
            return trajectory.error();
        request.move = toExecutablePlan(*trajectory);
        if (const VoidResult runnable = checkRunnable(*request.move, model); !runnable)
            return runnable.error();
        return request;
    }
    const Result<PosesFile> file = posesFromOptions(parser, QStringLiteral("cycle"));
    if (!file)
        return file.error();
    Result<FeedingPlan> planned = FeedingCyclePlanner(model).plan(file->poses, file->parameters);
    if (!planned)
        return planned.error();
    for (const JointPlan *plan : {&planned->plan, planned->afterContinue ? &*planned->afterContinue : nullptr}) {
        if (!plan)
            continue;
        if (const VoidResult runnable = checkRunnable(sharedExecutablePlan(*plan), model); !runnable)
            return runnable.error();
    }
    request.cycle = std::move(planned).value();
    return request;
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
    const auto request = requestFromOptions(parser, *model);
    if (!request)
        return failInput(request.error());
    const QString port = parser.isSet(QStringLiteral("port")) ? parser.value(QStringLiteral("port"))
                                                              : ports::defaultPortName();

    QTextStream err(stderr);
    QTextStream out(stdout);
    link::RobotLink robot(sim::defaultTransportFactory(fixedModel(*model)));
    // The GUI's runner: the same gate, the same cycle, the same wait at the mouth.
    session::FeedingSession runner(robot, *model);
    int exitCode = kExitFailure;
    std::unique_ptr<QSocketNotifier> continueKey; // Enter = Done, while the cycle waits at the mouth
    std::shared_ptr<const session::Motion> move; // the handle of the single move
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
        VoidResult started = Done{};
        if (request->move) {
            const auto motion = runner.runPlan(*request->move);
            started = motion ? VoidResult(Done{}) : VoidResult(motion.error());
            if (motion) {
                move = *motion;
                QObject::connect(move.get(), &session::Motion::ended, [&](session::Motion::Outcome outcome) {
                    if (outcome == session::Motion::Outcome::Reached)
                        finish(kExitOk);
                });
            }
        } else {
            started = runner.runCycle(*request->cycle);
        }
        if (!started) {
            err << "spoonbot-cli: " << started.error().message.c_str() << '\n';
            finish(kExitBadInput);
        }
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
        if (error.kind == link::LinkErrorKind::PlanRejected)
            return; // said where it was started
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
    });
    QObject::connect(&runner, &session::FeedingSession::cycleFinished, [&] { finish(kExitOk); });
    QObject::connect(&runner, &session::FeedingSession::stateChanged, [&](session::SessionState state) {
        if (state != session::SessionState::WaitingForDone || continueKey)
            return;
        err << "at the mouth: press Enter to retreat\n";
        err.flush();
        continueKey = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
        QObject::connect(continueKey.get(), &QSocketNotifier::activated, [&] {
            char line[256];
            [[maybe_unused]] const auto read = ::read(STDIN_FILENO, line, sizeof line); // a line, or EOF
            continueKey->setEnabled(false);
            runner.done();
            if (runner.state() == session::SessionState::WaitingForDone) {
                err << "spoonbot-cli: " << runner.faultReason() << '\n';
                finish(kExitBadInput);
            }
        });
    });
    const SigintStop sigint([&] {
        interrupted = true;
        runner.stop();
        QTimer::singleShot(1000, [&] { finish(kExitFailure); }); // if no reply comes
    });

    robot.connectTo(port, *model);
    if (robot.state() == link::LinkState::Disconnected)
        return kExitFailure; // could not open: the error was printed
    return QCoreApplication::exec();
}

} // namespace spoonbot::cli
