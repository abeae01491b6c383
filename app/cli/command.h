#pragma once
// One subcommand of spoonbot-cli: its name, a one-line summary and the function that runs it.

#include <QStringList>

namespace spoonbot::cli {

//! Exit codes of spoonbot-cli.
enum ExitCode {
    kExitOk = 0,
    kExitFailure = 1,  //!< the robot or the link failed while running
    kExitBadInput = 2, //!< bad arguments, unreachable target, limit violation
    kExitViolation = 3, //!< --strict: the plan was printed, but it breaks a joint limit
};

struct Command
{
    const char *name;
    const char *summary;
    //! Runs with the arguments after the subcommand name (argv[0] is the subcommand).
    int (*run)(const QStringList &arguments);
};

//! All subcommands, in the order `spoonbot-cli --help` lists them.
const QList<Command> &commands();

} // namespace spoonbot::cli
