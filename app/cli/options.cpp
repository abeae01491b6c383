#include "options.h"

#include "command.h"
#include "robotoption.h"

#include <QRegularExpression>
#include <QTextStream>

#include <cmath>

namespace spoonbot::cli {

void addFormatOption(QCommandLineParser &parser, const QStringList &allowed)
{
    parser.addOption({QStringLiteral("format"),
                      QStringLiteral("Output format: %1 (default %2).")
                          .arg(allowed.join(QLatin1Char('|')), allowed.first()),
                      QStringLiteral("format"), allowed.first()});
}

Result<Format> formatOption(const QCommandLineParser &parser, const QStringList &allowed)
{
    const QString value = parser.value(QStringLiteral("format"));
    if (!allowed.contains(value)) {
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("--format is '%1'; must be one of %2")
                         .arg(value, allowed.join(QLatin1Char('|')))
                         .toStdString()};
    }
    if (value == QLatin1String("json"))
        return Format::Json;
    if (value == QLatin1String("csv"))
        return Format::Csv;
    return Format::Text;
}

Result<double> parseNumber(const QString &text, const QString &option, const QString &unit)
{
    bool ok = false;
    const double value = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value)) {
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("--%1 is '%2'; must be a finite number in %3")
                         .arg(option, text, unit)
                         .toStdString()};
    }
    return value;
}

Result<std::vector<double>> parseNumberList(const QString &text, const QString &option,
                                            const QString &unit)
{
    std::vector<double> values;
    const QStringList parts = text.split(QLatin1Char(','));
    for (int i = 0; i < parts.size(); ++i) {
        const Result<double> value = parseNumber(parts[i], option, unit);
        if (!value) {
            return Error{ErrorCode::InvalidArgument,
                         QStringLiteral("--%1 item %2 is '%3'; must be a finite number in %4")
                             .arg(option)
                             .arg(i + 1)
                             .arg(parts[i], unit)
                             .toStdString()};
        }
        values.push_back(*value);
    }
    return values;
}

Result<JointVector> parseJointList(const QString &text, const QString &option, const QString &unit)
{
    const auto values = parseNumberList(text, option, unit);
    if (!values)
        return values.error();
    if (values->size() != std::size_t(kJointCount)) {
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("--%1 has %2 values; must have %3 (one per joint, in %4)")
                         .arg(option)
                         .arg(values->size())
                         .arg(kJointCount)
                         .arg(unit)
                         .toStdString()};
    }
    JointVector joints;
    for (int i = 0; i < kJointCount; ++i)
        joints[i] = (*values)[std::size_t(i)];
    return joints;
}

std::optional<int> parseArguments(QCommandLineParser &parser, const QStringList &arguments)
{
    parser.addHelpOption();
    if (!parser.parse(arguments))
        return failInput(parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        // Qt names the executable's full path; people (and the man page) type the subcommand.
        QString help = parser.helpText();
        help.replace(QRegularExpression(QStringLiteral("^Usage: \\S+")),
                     QStringLiteral("Usage: spoonbot-cli ") + arguments.first());
        QTextStream(stdout) << help;
        return kExitOk;
    }
    if (!parser.positionalArguments().isEmpty())
        return failInput(QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));
    return std::nullopt;
}

std::optional<int> parseCommand(QCommandLineParser &parser, const QStringList &arguments,
                                const QStringList &formats, Format &format)
{
    addRobotOption(parser);
    addFormatOption(parser, formats);
    if (const auto exit = parseArguments(parser, arguments))
        return exit;
    const auto parsed = formatOption(parser, formats);
    if (!parsed)
        return failInput(parsed.error());
    format = *parsed;
    return std::nullopt;
}

int failInput(const QString &message)
{
    QTextStream(stderr) << "spoonbot-cli: " << message << Qt::endl;
    return kExitBadInput;
}

int failInput(const Error &error)
{
    return failInput(QString::fromStdString(error.toString()));
}

} // namespace spoonbot::cli
