// spoonbot: the application. Opens on the saved port, else the first Arduino, else the
// simulated robot. Options: --screenshot DIR (saves a PNG of every screen and quits),
// --benchmark-startup (prints the time from process start to the window shown, and quits).

#include "mainwindow.h"
#include "robot/robotconfig.h"
#include "settings/settingsscreen.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QIcon>
#include <QScreen>
#include <QTabWidget>
#include <QTextStream>
#include <QTimer>
#include <QTranslator>

#include <chrono>

namespace {

//! Saves each tab of the window as DIR/<n>-<name>.png; returns the process exit code.
int saveScreenshots(spoonbot::MainWindow &window, const QString &directory)
{
    QDir().mkpath(directory);
    QTabWidget *tabs = window.tabs();
    for (int i = 0; i < tabs->count(); ++i) {
        tabs->setCurrentIndex(i);
        QCoreApplication::processEvents();
        const QString name = tabs->tabText(i).toLower().replace(QLatin1Char(' '), QLatin1Char('-'));
        const QString path = QStringLiteral("%1/%2-%3.png").arg(directory).arg(i + 1).arg(name);
        if (!window.grab().save(path)) {
            QTextStream(stderr) << "cannot write " << path << '\n';
            return 1;
        }
    }
    return 0;
}

//! The options of the GUI; built twice when --help or --version runs without a display.
struct CommandLine {
    QCommandLineParser parser;
    const QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                        QStringLiteral("Save every screen as PNG into DIR and quit."),
                                        QStringLiteral("DIR")};
    const QCommandLineOption startup{QStringLiteral("benchmark-startup"),
                                     QStringLiteral("Print the milliseconds from start to the window shown, and quit.")};
    const QCommandLineOption port{QStringLiteral("port"), QStringLiteral("Robot port (\"sim\" or a device path)."),
                                  QStringLiteral("NAME")};

    CommandLine()
    {
        parser.setApplicationDescription(
            QStringLiteral("Drive the spoon-feeding robot arm: feed, teach its poses, plan and compare "
                           "trajectories. Connects to the saved port, else the first Arduino found, "
                           "else the simulated robot."));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addOptions({screenshot, startup, port});
    }
};

bool asksForHelpOrVersion(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i) {
        const QByteArray argument(argv[i]);
        if (argument == "--help" || argument == "-h" || argument == "--help-all" || argument == "--version"
            || argument == "-v")
            return true;
    }
    return false;
}

void setApplicationIdentity()
{
    QCoreApplication::setApplicationName(QStringLiteral("spoonbot"));
    QCoreApplication::setOrganizationName(QStringLiteral("spoonbot"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SPOONBOT_VERSION));
}

} // namespace

int main(int argc, char **argv)
{
    const auto processStart = std::chrono::steady_clock::now();
    // --help and --version print and exit before a QApplication needs a display.
    if (asksForHelpOrVersion(argc, argv)) {
        QCoreApplication core(argc, argv);
        setApplicationIdentity();
        CommandLine commandLine;
        commandLine.parser.process(core);
    }
    QApplication app(argc, argv);
    setApplicationIdentity();
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/spoonbot/icons/spoonbot.svg")));
    QGuiApplication::setDesktopFileName(QStringLiteral(SPOONBOT_APP_ID));
    // The catalogues are installed in <prefix>/share/spoonbot/translations, beside <prefix>/bin.
    QTranslator translator;
    if (translator.load(QLocale(), QStringLiteral("spoonbot"), QStringLiteral("_"),
                        QCoreApplication::applicationDirPath() + QStringLiteral("/" SPOONBOT_TRANSLATIONS_RELATIVE)))
        QCoreApplication::installTranslator(&translator);

    CommandLine commandLine;
    const QCommandLineParser &parser = commandLine.parser;
    commandLine.parser.process(app);

    spoonbot::session::AppContext context;
    if (QFile::exists(spoonbot::SettingsScreen::robotFilePath())) {
        if (spoonbot::VoidResult s = context.config().load(spoonbot::SettingsScreen::robotFilePath()); !s)
            QTextStream(stderr) << "robot configuration not used: " << s.error().message.c_str() << '\n';
    }
    spoonbot::MainWindow window(context);
    window.fitTo(window.screen()->availableGeometry());
    window.show();
    context.connectTo(parser.isSet(commandLine.port) ? parser.value(commandLine.port) : spoonbot::SettingsScreen::savedPortName());

    if (parser.isSet(commandLine.startup)) {
        QCoreApplication::processEvents();
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - processStart).count();
        QTextStream(stdout) << "startup_to_window_shown_ms " << ms << '\n';
        return 0;
    }
    if (parser.isSet(commandLine.screenshot)) {
        // Let the simulated robot connect so the status shows what a user sees.
        QElapsedTimer waited;
        waited.start();
        while (context.link().state() != spoonbot::link::LinkState::Ready && waited.elapsed() < 5000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
        return saveScreenshots(window, parser.value(commandLine.screenshot));
    }
    return app.exec();
}
