// spoonbot-cli compare: several profiles of one move side by side, like the paper's Table VII
// (velocity and acceleration at 0, T/2 and T, and their peaks), for every joint.

#include "commandlist.h"
#include "jsonout.h"
#include "moveoptions.h"
#include "options.h"

#include "trajectory/metrics.h"

#include <QTextStream>

namespace spoonbot::cli {

namespace {

struct Row
{
    QString profile;
    double durationS = 0.0;
    TrajectoryMetrics metrics;
};

struct Quantity
{
    const char *name;
    double JointSample::*field;
    Peak JointMetrics::*peak;
};

constexpr Quantity kQuantities[] = {
    {"velocity", &JointSample::vDegS, &JointMetrics::velocity},
    {"acceleration", &JointSample::aDegS2, &JointMetrics::acceleration},
};

QJsonObject quantityJson(const JointMetrics &m, const Quantity &q)
{
    return {{QStringLiteral("start"), m.start.*q.field},
            {QStringLiteral("middle"), m.middle.*q.field},
            {QStringLiteral("end"), m.end.*q.field},
            {QStringLiteral("peak"), (m.*q.peak).value},
            {QStringLiteral("peak_t"), (m.*q.peak).tS}};
}

void printJsonRows(const std::vector<Row> &rows)
{
    QJsonArray profiles;
    for (const Row &row : rows) {
        QJsonArray joints;
        for (int joint = 0; joint < kJointCount; ++joint) {
            const JointMetrics &m = row.metrics.joints[std::size_t(joint)];
            QJsonObject object{{QStringLiteral("joint"), joint + 1}};
            for (const Quantity &q : kQuantities)
                object.insert(QString::fromLatin1(q.name), quantityJson(m, q));
            joints.append(object);
        }
        profiles.append(QJsonObject{{QStringLiteral("profile"), row.profile},
                                    {QStringLiteral("duration_s"), row.durationS},
                                    {QStringLiteral("joints"), joints}});
    }
    printJson({{QStringLiteral("profiles"), profiles}});
}

void printTable(const std::vector<Row> &rows, bool csv)
{
    QTextStream out(stdout);
    const QString separator = csv ? QStringLiteral(",") : QStringLiteral("  ");
    auto cell = [csv](const QString &text, int width) { return csv ? text : text.rightJustified(width); };
    auto number = [&](double value) { return cell(QString::number(value, 'f', csv ? 9 : 3), 10); };
    out << QStringList{cell(QStringLiteral("profile"), 10), cell(QStringLiteral("joint"), 5),
                       cell(QStringLiteral("quantity"), 12), cell(QStringLiteral("t=0"), 10),
                       cell(QStringLiteral("t=T/2"), 10), cell(QStringLiteral("t=T"), 10),
                       cell(QStringLiteral("peak"), 10), cell(QStringLiteral("T [s]"), 10)}
               .join(separator)
        << '\n';
    for (const Row &row : rows) {
        for (int joint = 0; joint < kJointCount; ++joint) {
            const JointMetrics &m = row.metrics.joints[std::size_t(joint)];
            for (const Quantity &q : kQuantities) {
                out << QStringList{cell(row.profile, 10), cell(QString::number(joint + 1), 5),
                                   cell(QString::fromLatin1(q.name), 12), number(m.start.*q.field),
                                   number(m.middle.*q.field), number(m.end.*q.field),
                                   number((m.*q.peak).value), number(row.durationS)}
                           .join(separator)
                    << '\n';
            }
        }
    }
    if (!csv)
        out << "velocity in deg/s, acceleration in deg/s^2\n";
}

} // namespace

int runCompare(const QStringList &arguments)
{
    const QStringList formats = {QStringLiteral("text"), QStringLiteral("json"), QStringLiteral("csv")};
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Velocity and acceleration of several profiles at 0, T/2, T and their peaks."));
    parser.addOption({QStringLiteral("profiles"), QStringLiteral("Comma-separated profile names."), QStringLiteral("names"),
                      QStringLiteral("parabolic,cubic,septic,nonic")});
    addMoveOptions(parser);
    addNoLimitsOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, formats, format))
        return *exit;
    std::vector<Row> rows;
    for (const QString &name : parser.value(QStringLiteral("profiles")).split(QLatin1Char(','))) {
        const auto trajectory = planFromOptions(parser, name.trimmed(), jointCheckFromOptions(parser));
        if (!trajectory)
            return failInput(trajectory.error());
        rows.push_back({QString::fromStdString(toString(trajectory->input().profile)), trajectory->durationS(),
                        computeMetrics(*trajectory)});
    }
    if (format == Format::Json)
        printJsonRows(rows);
    else
        printTable(rows, format == Format::Csv);
    return kExitOk;
}

} // namespace spoonbot::cli
