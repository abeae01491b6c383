#include "plancases.h"

#include "command.h"
#include "jsonout.h"

#include "common/numberformat.h"
#include "trajectory/otgcasefile.h"
#include "trajectory/otgplanner.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

#include <chrono>
#include <optional>

namespace spoonbot::cli {

namespace {

struct CaseResult
{
    QString id;
    std::optional<double> durationS; //!< [s], empty when refused
    double planNs = 0.0;             //!< [ns] wall clock of the one plan
};

//! The planner ends at a = 0: a row asking for another goal acceleration is refused by name.
std::optional<Error> goalAccelError(const OtgCase &c)
{
    for (int j = 0; j < kJointCount; ++j) {
        if (c.goalAccelDegS2[j] != 0.0)
            return Error{ErrorCode::Infeasible, "joint " + std::to_string(j + 1) + ": goal acceleration (af) is "
                                                    + formatNumber(c.goalAccelDegS2[j], 6) + " deg/s^2; the planner ends at 0", j};
    }
    return std::nullopt;
}

CaseResult planCase(const OtgCase &c)
{
    CaseResult out{QString::fromStdString(c.id), std::nullopt, 0.0};
    if (const std::optional<Error> bad = goalAccelError(c)) {
        QTextStream(stderr) << "spoonbot-cli: case " << out.id << ": " << QString::fromStdString(bad->toString()) << Qt::endl;
        return out;
    }
    const auto start = std::chrono::steady_clock::now();
    const Result<OtgTrajectory> plan = planOtg(c.input);
    out.planNs = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    if (plan)
        out.durationS = plan->durationS();
    else
        QTextStream(stderr) << "spoonbot-cli: case " << out.id << ": " << QString::fromStdString(plan.error().toString()) << Qt::endl;
    return out;
}

} // namespace

int runPlanCases(const QString &path, Format format)
{
    const Result<std::vector<OtgCase>> cases = readOtgCases(path.toStdString());
    if (!cases)
        return failInput(cases.error());
    std::vector<CaseResult> results;
    results.reserve(cases->size());
    for (const OtgCase &c : *cases)
        results.push_back(planCase(c));

    if (format == Format::Json) {
        QJsonArray rows;
        for (const CaseResult &r : results) {
            QJsonObject row{{QStringLiteral("case"), r.id}, {QStringLiteral("plan_ns"), r.planNs}};
            row[QStringLiteral("duration_s")] = r.durationS ? QJsonValue(*r.durationS) : QJsonValue();
            rows.append(row);
        }
        printJson(QJsonObject{{QStringLiteral("schema"), QStringLiteral("spoonbot.plancases/1")},
                              {QStringLiteral("source"), path},
                              {QStringLiteral("cases"), rows}});
        return kExitOk;
    }
    QByteArray csv = "case,duration_s,plan_ns\n";
    for (const CaseResult &r : results) {
        csv += r.id.toUtf8() + ',' + (r.durationS ? QByteArray::number(*r.durationS, 'g', 17) : QByteArray()) + ','
               + QByteArray::number(r.planNs, 'f', 0) + '\n';
    }
    printBytes(csv);
    return kExitOk;
}

} // namespace spoonbot::cli
