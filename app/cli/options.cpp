#include "options.h"

#include "command.h"
#include "robotoption.h"

#include <QRegularExpression>
#include <QTextStream>

#include <cmath>

namespace spoonbot::cli {

namespace {

const QStringList kFormats = {QStringLiteral("text"), QStringLiteral("json"), QStringLiteral("csv")};

} // namespace

void addFormatOption(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("format"),
                      QStringLiteral("Output format: text|json|csv (default text; JSON and CSV as in docs/export-schema.md)."),
                      QStringLiteral("format"), kFormats.first()});
}

Result<Format> formatOption(const QCommandLineParser &parser)
{
    const QString value = parser.value(QStringLiteral("format"));
    if (!kFormats.contains(value)) {
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("--format is '%1'; must be one of %2")
                         .arg(value, kFormats.join(QLatin1Char('|')))
                         .toStdString()};
    }
    if (value == QLatin1String("json"))
        return Format::Json;
    if (value == QLatin1String("csv"))
        return Format::Csv;
    return Format::Text;
}

namespace {

QString number(double value)
{
    return QString::number(value, 'g', 6);
}

//! The number in `text` and, when it is not acceptable, the rest of the message after
//! "--option is " ("'x'; must be a finite number in s", "1e-12 s; must be 0.02…3600 s").
struct CheckedNumber
{
    double value = 0.0;
    QString problem; //!< empty = acceptable
};

CheckedNumber checkNumber(const QString &text, const QString &unit, NumberRange range)
{
    bool ok = false;
    const double value = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value))
        return {value, QStringLiteral("'%1'; must be a finite number in %2").arg(text, unit)};
    if (value < range.min || value > range.max) {
        return {value, QStringLiteral("%1 %2; must be %3…%4 %2")
                           .arg(number(value), unit, number(range.min), number(range.max))};
    }
    return {value, {}};
}

Error invalid(const QString &message, int joint = -1)
{
    return Error{ErrorCode::InvalidArgument, message.toStdString(), joint};
}

} // namespace

Result<double> parseNumber(const QString &text, const QString &option, const QString &unit, NumberRange range)
{
    const CheckedNumber checked = checkNumber(text, unit, range);
    if (!checked.problem.isEmpty())
        return invalid(QStringLiteral("--%1 is %2").arg(option, checked.problem));
    return checked.value;
}

Result<std::vector<double>> parseNumberList(const QString &text, const QString &option,
                                            const QString &unit, NumberRange range)
{
    std::vector<double> values;
    const QStringList parts = text.split(QLatin1Char(','));
    for (int i = 0; i < parts.size(); ++i) {
        const CheckedNumber checked = checkNumber(parts[i], unit, range);
        if (!checked.problem.isEmpty())
            return invalid(QStringLiteral("--%1 item %2 is %3").arg(option).arg(i + 1).arg(checked.problem), i);
        values.push_back(checked.value);
    }
    return values;
}

Result<JointVector> parseJointList(const QString &text, const QString &option, const QString &unit,
                                   NumberRange range)
{
    const auto values = parseNumberList(text, option, unit, range);
    if (!values)
        return values.error();
    if (values->size() != std::size_t(kJointCount)) {
        return invalid(QStringLiteral("--%1 has %2 values; must have %3 (one per joint, in %4)")
                           .arg(option)
                           .arg(values->size())
                           .arg(kJointCount)
                           .arg(unit));
    }
    JointVector joints;
    for (int i = 0; i < kJointCount; ++i)
        joints[i] = (*values)[std::size_t(i)];
    return joints;
}

Result<JointMask> parseJointNumbers(const QString &text, const QString &option)
{
    JointMask mask{};
    const QStringList parts = text.split(QLatin1Char(','));
    for (int i = 0; i < parts.size(); ++i) {
        bool ok = false;
        const int joint = parts[i].trimmed().toInt(&ok);
        if (!ok || joint < 1 || joint > kJointCount) {
            return invalid(QStringLiteral("--%1 item %2 is '%3'; must be a joint number 1…%4")
                               .arg(option)
                               .arg(i + 1)
                               .arg(parts[i])
                               .arg(kJointCount));
        }
        mask[std::size_t(joint - 1)] = true;
    }
    return mask;
}

void addNoLimitsOption(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("no-limits"),
                      QStringLiteral("Accept joint angles outside the robot's joint ranges (up to %1 deg either way); "
                                     "for computing only, run never does.")
                          .arg(kMaxAbsAngleDeg)});
}

JointCheck jointCheckFromOptions(const QCommandLineParser &parser)
{
    return parser.isSet(QStringLiteral("no-limits")) ? JointCheck::NoLimits : JointCheck::RobotUnlessNoLimits;
}

Result<JointVector> parseJointAngles(const QString &text, const QString &option, const RobotModel &model,
                                     JointCheck check)
{
    const QString unit = QStringLiteral("deg");
    if (check == JointCheck::NoLimits)
        return parseJointList(text, option, unit, {-kMaxAbsAngleDeg, kMaxAbsAngleDeg});
    const auto joints = parseJointList(text, option, unit);
    if (!joints)
        return joints;
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &limits = model.limits[std::size_t(i)];
        const double q = (*joints)[i];
        if (q >= limits.minDeg && q <= limits.maxDeg)
            continue;
        QString message = QStringLiteral("--%1 item %2 is %3 deg; joint %2 allows %4…%5 deg")
                              .arg(option)
                              .arg(i + 1)
                              .arg(number(q), number(limits.minDeg), number(limits.maxDeg));
        if (check == JointCheck::RobotUnlessNoLimits)
            message += QStringLiteral(" (use --no-limits to plan outside them)");
        return Error{ErrorCode::JointLimit, message.toStdString(), i};
    }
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

std::optional<int> parseCommand(QCommandLineParser &parser, const QStringList &arguments, Format &format)
{
    addRobotOption(parser);
    return parseFormatCommand(parser, arguments, format);
}

std::optional<int> parseFormatCommand(QCommandLineParser &parser, const QStringList &arguments, Format &format)
{
    addFormatOption(parser);
    if (const auto exit = parseArguments(parser, arguments))
        return exit;
    const auto parsed = formatOption(parser);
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

int fail(const Error &error)
{
    failInput(error);
    return error.code == ErrorCode::Io || error.code == ErrorCode::DiskFull ? kExitFailure : kExitBadInput;
}

} // namespace spoonbot::cli
