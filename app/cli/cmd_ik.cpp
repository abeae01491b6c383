// spoonbot-cli ik --position X,Y,Z --pitch P [--seed J1,...,J5]: joint angles for a spoon pose.

#include "commandlist.h"
#include "jsonout.h"
#include "options.h"
#include "robotoption.h"

#include "kinematics/iksolverspoonsearch.h"

#include <QByteArrayList>
#include <QTextStream>

namespace spoonbot::cli {

namespace {

//! Spoon tip positions worth solving for: far beyond any arm of this kind [mm].
constexpr NumberRange kPositionRangeMm{-10000.0, 10000.0};

} // namespace

int runIk(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Joint angles [deg] that put the spoon tip at a position [mm] with a pitch [deg]."));
    parser.addOption({QStringLiteral("position"), QStringLiteral("Spoon tip in the base frame [mm]."), QStringLiteral("X,Y,Z")});
    parser.addOption({QStringLiteral("pitch"), QStringLiteral("Spoon handle above horizontal [deg] (0 = level)."), QStringLiteral("deg"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Prefer the solution nearest these angles [deg]."), QStringLiteral("J1,...,J5")});
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, format))
        return *exit;
    if (!parser.isSet(QStringLiteral("position")))
        return failInput(QStringLiteral("--position is required (X,Y,Z in mm)"));
    const auto position = parseNumberList(parser.value(QStringLiteral("position")), QStringLiteral("position"),
                                          QStringLiteral("mm"), kPositionRangeMm);
    if (!position)
        return failInput(position.error());
    if (position->size() != 3)
        return failInput(QStringLiteral("--position has %1 values; must have 3 (X,Y,Z in mm)").arg(position->size()));
    const auto pitch = parseNumber(parser.value(QStringLiteral("pitch")), QStringLiteral("pitch"), QStringLiteral("deg"),
                                   {-180.0, 180.0});
    if (!pitch)
        return failInput(pitch.error());
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    std::optional<JointVector> seed;
    if (parser.isSet(QStringLiteral("seed"))) {
        const auto parsed = parseJointAngles(parser.value(QStringLiteral("seed")), QStringLiteral("seed"), *model,
                                             JointCheck::Robot);
        if (!parsed)
            return failInput(parsed.error());
        seed = *parsed;
    }

    IkSolverSpoonSearch solver(*model);
    const SpoonTarget target{Eigen::Vector3d((*position)[0], (*position)[1], (*position)[2]), *pitch};
    const auto joints = solver.cartToJnt(target, seed);
    if (!joints)
        return failInput(joints.error());
    const IkDiagnostics &diagnostics = solver.diagnostics();
    if (format == Format::Json) {
        printJson({{QStringLiteral("schema"), QStringLiteral("spoonbot.ik/1")},
                   {QStringLiteral("joints_deg"), toJsonArray(*joints)},
                   {QStringLiteral("residual_mm"), diagnostics.residualMm},
                   {QStringLiteral("residual_pitch_deg"), diagnostics.residualPitchDeg},
                   {QStringLiteral("evaluations"), diagnostics.evaluations}});
        return kExitOk;
    }
    QTextStream out(stdout);
    if (format == Format::Csv) {
        out << "q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,residual_mm,residual_pitch_deg,evaluations\n";
        QByteArrayList row;
        for (const double value : *joints)
            row << csvNumber(value);
        row << csvNumber(diagnostics.residualMm) << csvNumber(diagnostics.residualPitchDeg)
            << QByteArray::number(diagnostics.evaluations);
        out << row.join(',') << '\n';
        return kExitOk;
    }
    out << "joints_deg: " << joinNumbers(*joints, 4) << '\n';
    out << "residual_mm: " << QString::number(diagnostics.residualMm, 'g', 3) << '\n';
    return kExitOk;
}

} // namespace spoonbot::cli
