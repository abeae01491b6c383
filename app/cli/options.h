#pragma once
// Parsing of the command line's values. Every error names the option, the value and the unit.

#include "common/error.h"
#include "common/types.h"

#include <QCommandLineParser>
#include <QString>

#include <optional>
#include <vector>

namespace spoonbot::cli {

enum class Format { Text, Json, Csv };

//! Adds --format with the given allowed values (the first is the default).
void addFormatOption(QCommandLineParser &parser, const QStringList &allowed);
Result<Format> formatOption(const QCommandLineParser &parser, const QStringList &allowed);

//! "a,b,c" → numbers; `option` and `unit` name the field in errors.
Result<std::vector<double>> parseNumberList(const QString &text, const QString &option,
                                            const QString &unit);
//! Exactly five comma-separated numbers.
Result<JointVector> parseJointList(const QString &text, const QString &option, const QString &unit);
//! One finite number.
Result<double> parseNumber(const QString &text, const QString &option, const QString &unit);

//! Adds --help and parses. Returns std::nullopt to go on, or the exit code to return at once
//! (kExitOk after printing --help, kExitBadInput after printing a parse error).
std::optional<int> parseArguments(QCommandLineParser &parser, const QStringList &arguments);

//! What most subcommands share: adds --robot, --format (`formats`, the first is the default)
//! and --help, then parses. Returns std::nullopt with `format` set to go on, or the exit code
//! to return at once.
std::optional<int> parseCommand(QCommandLineParser &parser, const QStringList &arguments,
                                const QStringList &formats, Format &format);

//! Prints "spoonbot-cli: <message>" to stderr and returns kExitBadInput.
int failInput(const QString &message);
int failInput(const Error &error);

} // namespace spoonbot::cli
