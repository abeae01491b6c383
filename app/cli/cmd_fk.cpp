// spoonbot-cli fk --joints J1,...,J5: spoon pose by forward kinematics.

#include "commandlist.h"
#include "jsonout.h"
#include "options.h"
#include "robotoption.h"

#include "kinematics/fksolverdh.h"

#include <QByteArrayList>
#include <QTextStream>

namespace spoonbot::cli {

int runFk(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Spoon tip position [mm], rotation and pitch [deg] for joint angles [deg]."));
    parser.addOption({QStringLiteral("joints"), QStringLiteral("Five joint angles [deg]."), QStringLiteral("J1,...,J5")});
    addNoLimitsOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, format))
        return *exit;
    if (!parser.isSet(QStringLiteral("joints")))
        return failInput(QStringLiteral("--joints is required (five angles in deg)"));
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    const auto joints = parseJointAngles(parser.value(QStringLiteral("joints")), QStringLiteral("joints"), *model,
                                         jointCheckFromOptions(parser));
    if (!joints)
        return failInput(joints.error());

    const SpoonPose pose = FkSolverDh(*model).jntToSpoon(*joints);
    const Eigen::Matrix3d rotation = pose.T_base_tool.rotation();
    if (format == Format::Json) {
        QJsonArray rows;
        for (int r = 0; r < 3; ++r)
            rows.append(toJsonArray(Eigen::Vector3d(rotation.row(r).transpose())));
        printJson({{QStringLiteral("schema"), QStringLiteral("spoonbot.pose/1")},
                   {QStringLiteral("joints_deg"), toJsonArray(*joints)},
                   {QStringLiteral("position_mm"), toJsonArray(pose.tipMm)},
                   {QStringLiteral("rotation"), rows},
                   {QStringLiteral("pitch_deg"), pose.pitchDeg},
                   {QStringLiteral("up_normal"), toJsonArray(pose.upNormal)}});
        return kExitOk;
    }
    QTextStream out(stdout);
    if (format == Format::Csv) {
        out << "q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,x_mm,y_mm,z_mm,pitch_deg,up_x,up_y,up_z";
        for (int r = 1; r <= 3; ++r)
            for (int c = 1; c <= 3; ++c)
                out << ",r" << r << c;
        out << '\n';
        QByteArrayList row;
        for (const double value : *joints)
            row << csvNumber(value);
        for (int k = 0; k < 3; ++k)
            row << csvNumber(pose.tipMm[k]);
        row << csvNumber(pose.pitchDeg);
        for (int k = 0; k < 3; ++k)
            row << csvNumber(pose.upNormal[k]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                row << csvNumber(rotation(r, c));
        out << row.join(',') << '\n';
        return kExitOk;
    }
    out << "position_mm: " << joinNumbers(pose.tipMm, 3) << '\n';
    out << "rotation:\n";
    for (int r = 0; r < 3; ++r)
        out << "  " << joinNumbers(rotation.row(r).transpose(), 6) << '\n';
    out << "pitch_deg: " << QString::number(pose.pitchDeg, 'f', 3) << '\n';
    out << "up_normal: " << joinNumbers(pose.upNormal, 6) << '\n';
    return kExitOk;
}

} // namespace spoonbot::cli
