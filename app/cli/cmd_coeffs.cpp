// spoonbot-cli coeffs: polynomial coefficients of a move per joint, in ascending powers of t
// (comparable with the paper's Tables IV and VI).

#include "commandlist.h"
#include "jsonout.h"
#include "moveoptions.h"
#include "options.h"

#include <QTextStream>

namespace spoonbot::cli {

int runCoeffs(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Coefficients c0, c1, ... of q(t) = c0 + c1 t + c2 t^2 + ... per joint [deg/s^k]."));
    parser.addOption({QStringLiteral("profile"), QStringLiteral("A polynomial profile: linear|parabolic|cubic|quintic|septic|nonic|poly:N"),
                      QStringLiteral("name"), QStringLiteral("septic")});
    addMoveOptions(parser);
    addNoLimitsOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, format))
        return *exit;
    const auto trajectory = planFromOptions(parser, parser.value(QStringLiteral("profile")), jointCheckFromOptions(parser));
    if (!trajectory)
        return failInput(trajectory.error());

    std::vector<Eigen::VectorXd> perJoint;
    for (int joint = 0; joint < kJointCount; ++joint) {
        const auto coefficients = trajectory->coefficients(joint);
        if (!coefficients)
            return failInput(coefficients.error());
        perJoint.push_back(Eigen::Map<const Eigen::VectorXd>(coefficients->data(), Eigen::Index(coefficients->size())));
    }

    const QString note = QString::fromStdString(freeEndCondition(trajectory->input().profile));
    QTextStream out(stdout);
    if (format == Format::Json) {
        QJsonArray joints;
        for (int joint = 0; joint < kJointCount; ++joint)
            joints.append(QJsonObject{{QStringLiteral("joint"), joint + 1},
                                      {QStringLiteral("coefficients"), toJsonArray(perJoint[std::size_t(joint)])}});
        QJsonObject json{{QStringLiteral("schema"), QStringLiteral("spoonbot.coeffs/1")},
                         {QStringLiteral("profile"), QString::fromStdString(toString(trajectory->input().profile))},
                         {QStringLiteral("duration_s"), trajectory->durationS()},
                         {QStringLiteral("joints"), joints}};
        if (!note.isEmpty())
            json.insert(QStringLiteral("note"), note);
        printJson(json);
        return kExitOk;
    }
    if (format == Format::Csv) {
        out << "joint";
        for (Eigen::Index k = 0; k < perJoint.front().size(); ++k)
            out << ",c" << k << (k == 0 ? QStringLiteral("_deg") : QStringLiteral("_deg_s%1").arg(k == 1 ? QString() : QString::number(k)));
        out << '\n';
        for (int joint = 0; joint < kJointCount; ++joint) {
            out << joint + 1;
            for (Eigen::Index k = 0; k < perJoint[std::size_t(joint)].size(); ++k)
                out << ',' << csvNumber(perJoint[std::size_t(joint)][k]);
            out << '\n';
        }
        return kExitOk;
    }
    out << "profile " << QString::fromStdString(toString(trajectory->input().profile)) << ", duration "
        << QString::number(trajectory->durationS(), 'f', 4) << " s; q(t) = c0 + c1 t + c2 t^2 + ...\n";
    if (!note.isEmpty())
        out << "note: " << note << '\n';
    for (int joint = 0; joint < kJointCount; ++joint) {
        out << "joint " << joint + 1 << ':';
        for (Eigen::Index k = 0; k < perJoint[std::size_t(joint)].size(); ++k)
            out << "  c" << k << '=' << QString::number(perJoint[std::size_t(joint)][k], 'g', 6);
        out << '\n';
    }
    return kExitOk;
}

} // namespace spoonbot::cli
