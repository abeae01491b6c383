#pragma once
// Parsing of the command line's values. Every error names the option, the value and the unit.

#include "common/error.h"
#include "common/types.h"
#include "compare/comparisoncurve.h"
#include "export/exportschema.h"
#include "protocol/protocol.h"
#include "robot/robotmodel.h"

#include <QCommandLineParser>
#include <QString>

#include <limits>
#include <optional>
#include <vector>

namespace spoonbot::cli {

enum class Format { Text, Json, Csv };

//! Adds --format text|json|csv (default text): every subcommand that prints data takes all three.
void addFormatOption(QCommandLineParser &parser);
Result<Format> formatOption(const QCommandLineParser &parser);

//! Inclusive bounds of an option's value [the option's unit]; the default is any finite number.
struct NumberRange
{
    double min = -std::numeric_limits<double>::max();
    double max = std::numeric_limits<double>::max();
};

//! Shortest move or segment: one servo period, the robot's smallest step in time [s].
inline constexpr double kMinDurationS = proto::kServoPeriodMs / 1000.0;
//! Longest move or segment worth planning [s]; longer ones come from absurd limits.
inline constexpr double kMaxDurationS = 3600.0;
inline constexpr NumberRange kDurationRange{kMinDurationS, kMaxDurationS}; //!< [s]
inline constexpr NumberRange kRateRange{0.1, 10000.0};                      //!< sampling [Hz]
//! Largest joint angle anyone means, even with --no-limits: ten turns [deg].
inline constexpr double kMaxAbsAngleDeg = 3600.0;

//! "a,b,c" → numbers, each within `range`; `option` and `unit` name the field in errors.
Result<std::vector<double>> parseNumberList(const QString &text, const QString &option,
                                            const QString &unit, NumberRange range = {});
//! Exactly five comma-separated numbers, each within `range`.
Result<JointVector> parseJointList(const QString &text, const QString &option, const QString &unit,
                                   NumberRange range = {});
//! One finite number within `range`.
Result<double> parseNumber(const QString &text, const QString &option, const QString &unit,
                           NumberRange range = {});

//! "5" or "1,3,5": joint numbers (1-based, as everywhere on the command line) → a mask.
Result<JointMask> parseJointNumbers(const QString &text, const QString &option);

//! How joint angles given on the command line are checked.
enum class JointCheck {
    Robot,               //!< within the robot's range of each joint; nothing overrides it
    RobotUnlessNoLimits, //!< within the robot's range; the command offers --no-limits
    NoLimits,            //!< --no-limits was given: only within ±kMaxAbsAngleDeg
};

//! Adds --no-limits (for commands that compute but never move the arm).
void addNoLimitsOption(QCommandLineParser &parser);
//! RobotUnlessNoLimits, or NoLimits when --no-limits is set (addNoLimitsOption was called).
JointCheck jointCheckFromOptions(const QCommandLineParser &parser);
//! Five joint angles [deg], each checked against `model`'s joint range as `check` says.
Result<JointVector> parseJointAngles(const QString &text, const QString &option, const RobotModel &model,
                                     JointCheck check);

//! Adds --help and parses. Returns std::nullopt to go on, or the exit code to return at once
//! (kExitOk after printing --help, kExitBadInput after printing a parse error).
std::optional<int> parseArguments(QCommandLineParser &parser, const QStringList &arguments);

//! What most subcommands share: adds --robot, --format and --help, then parses. Returns
//! std::nullopt with `format` set to go on, or the exit code to return at once.
std::optional<int> parseCommand(QCommandLineParser &parser, const QStringList &arguments, Format &format);
//! parseCommand without --robot.
std::optional<int> parseFormatCommand(QCommandLineParser &parser, const QStringList &arguments, Format &format);

//! Prints "spoonbot-cli: <message>" to stderr and returns kExitBadInput.
int failInput(const QString &message);
int failInput(const Error &error);
//! Prints the error like failInput; returns kExitFailure for a file that could not be
//! written (Io, DiskFull), else kExitBadInput.
int fail(const Error &error);

} // namespace spoonbot::cli
