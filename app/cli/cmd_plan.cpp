// spoonbot-cli plan: plan one synchronized move and print its samples and metrics.

#include "commandlist.h"
#include "jsonout.h"
#include "moveoptions.h"
#include "options.h"

#include "trajectory/metrics.h"

#include <QTextStream>

#include <cmath>

namespace spoonbot::cli {

namespace {

const QStringList kFormats = {QStringLiteral("text"), QStringLiteral("json"), QStringLiteral("csv")};

Result<std::vector<TimedJointState>> samplesFromOptions(const QCommandLineParser &parser, const Trajectory &trajectory)
{
    if (parser.isSet(QStringLiteral("at"))) {
        const auto times = parseNumberList(parser.value(QStringLiteral("at")), QStringLiteral("at"), QStringLiteral("s"),
                                           {0.0, trajectory.durationS()});
        if (!times)
            return times.error();
        return trajectory.sampleAt(*times);
    }
    const auto rate = parseNumber(parser.value(QStringLiteral("rate")), QStringLiteral("rate"), QStringLiteral("Hz"), kRateRange);
    if (!rate)
        return rate.error();
    return trajectory.sample(*rate);
}

QJsonValue finiteOrNull(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue();
}

QJsonArray peaks(const TrajectoryMetrics &metrics, Peak JointMetrics::*peak)
{
    QJsonArray array;
    for (const JointMetrics &joint : metrics.joints)
        array.append(finiteOrNull((joint.*peak).value));
    return array;
}

void printCsv(const std::vector<TimedJointState> &samples)
{
    QTextStream out(stdout);
    out << "t";
    for (const char *prefix : {"q", "v", "a", "j"}) {
        for (int joint = 1; joint <= kJointCount; ++joint)
            out << ',' << prefix << joint;
    }
    out << '\n';
    for (const TimedJointState &sample : samples) {
        out << QString::number(sample.tS, 'g', 12);
        for (const JointVector *values : {&sample.state.q, &sample.state.v, &sample.state.a, &sample.state.j}) {
            for (int joint = 0; joint < kJointCount; ++joint)
                out << ',' << QString::number((*values)[joint], 'g', 12);
        }
        out << '\n';
    }
}

QJsonObject toJson(const Trajectory &trajectory, const std::vector<TimedJointState> &samples,
                   const TrajectoryMetrics &metrics)
{
    QJsonArray jsonSamples;
    for (const TimedJointState &sample : samples) {
        jsonSamples.append(QJsonObject{{QStringLiteral("t"), sample.tS},
                                       {QStringLiteral("q"), toJsonArray(sample.state.q)},
                                       {QStringLiteral("v"), toJsonArray(sample.state.v)},
                                       {QStringLiteral("a"), toJsonArray(sample.state.a)},
                                       {QStringLiteral("j"), toJsonArray(sample.state.j)}});
    }
    QJsonArray violations;
    for (const LimitViolation &violation : metrics.violations)
        violations.append(QString::fromStdString(violation.toString()));
    QJsonObject json{{QStringLiteral("profile"), QString::fromStdString(toString(trajectory.input().profile))},
                     {QStringLiteral("duration_s"), trajectory.durationS()},
                     {QStringLiteral("samples"), jsonSamples},
                     {QStringLiteral("metrics"),
                      QJsonObject{{QStringLiteral("peak_velocity"), peaks(metrics, &JointMetrics::velocity)},
                                  {QStringLiteral("peak_acceleration"), peaks(metrics, &JointMetrics::acceleration)},
                                  {QStringLiteral("peak_jerk"), peaks(metrics, &JointMetrics::jerk)},
                                  {QStringLiteral("violations"), violations}}}};
    if (const QString note = freeEndCondition(trajectory.input().profile); !note.isEmpty())
        json.insert(QStringLiteral("note"), note);
    return json;
}

void printText(const Trajectory &trajectory, const std::vector<TimedJointState> &samples,
               const TrajectoryMetrics &metrics)
{
    QTextStream out(stdout);
    out << "profile " << QString::fromStdString(toString(trajectory.input().profile)) << ", duration "
        << QString::number(trajectory.durationS(), 'f', 4) << " s, " << samples.size() << " samples\n";
    if (const QString note = freeEndCondition(trajectory.input().profile); !note.isEmpty())
        out << "note: " << note << '\n';
    out << "joint   peak v [deg/s]   peak a [deg/s^2]   peak j [deg/s^3]\n";
    for (int joint = 0; joint < kJointCount; ++joint) {
        const JointMetrics &m = metrics.joints[std::size_t(joint)];
        out << QString::number(joint + 1).leftJustified(8)
            << QString::number(m.velocity.value, 'f', 4).rightJustified(14)
            << QString::number(m.acceleration.value, 'f', 4).rightJustified(19)
            << QString::number(m.jerk.value, 'f', 4).rightJustified(19) << '\n';
    }
    for (const LimitViolation &violation : metrics.violations)
        out << "violation: " << QString::fromStdString(violation.toString()) << '\n';
}

} // namespace

int runPlan(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Plan one synchronized move of all joints and sample it."));
    parser.addOption({QStringLiteral("profile"), QStringLiteral("linear|parabolic|cubic|quintic|septic|nonic|poly:N|lspb|cycloidal|scurve"),
                      QStringLiteral("name"), QStringLiteral("septic")});
    addMoveOptions(parser);
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Sampling rate [Hz] (default 50)."), QStringLiteral("Hz"), QStringLiteral("50")});
    parser.addOption({QStringLiteral("at"), QStringLiteral("Sample at these times [s], each within 0..T, instead."),
                      QStringLiteral("T1,T2,...")});
    addNoLimitsOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, kFormats, format))
        return *exit;
    const auto trajectory = planFromOptions(parser, parser.value(QStringLiteral("profile")), jointCheckFromOptions(parser));
    if (!trajectory)
        return failInput(trajectory.error());
    const auto samples = samplesFromOptions(parser, *trajectory);
    if (!samples)
        return failInput(samples.error());
    const TrajectoryMetrics metrics = computeMetrics(*trajectory);

    switch (format) {
    case Format::Csv:
        printCsv(*samples);
        if (const QString note = freeEndCondition(trajectory->input().profile); !note.isEmpty())
            QTextStream(stderr) << "spoonbot-cli: note: " << note << Qt::endl; // CSV stays plain rows
        break;
    case Format::Json: printJson(toJson(*trajectory, *samples, metrics)); break;
    case Format::Text: printText(*trajectory, *samples, metrics); break;
    }
    return kExitOk;
}

} // namespace spoonbot::cli
