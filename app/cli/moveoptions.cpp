#include "moveoptions.h"

#include "options.h"
#include "robotoption.h"

#include "trajectory/planner.h"

namespace spoonbot::cli {

namespace {

struct JointOption
{
    const char *name;
    const char *unit;
    const char *help;
    NumberRange range; //!< of each value [unit]
};

// Bounds far outside any servo arm, so only typos and absurd values meet them: a limit
// below its minimum makes an hours-long move, one above its maximum means no limit at all.
constexpr double kMaxVelocityDegS = 1e4;
constexpr double kMaxAccelDegS2 = 1e6;
constexpr double kMaxJerkDegS3 = 1e8;
constexpr double kMaxSnapDegS4 = 1e10;
constexpr double kMinLimit = 0.1; //!< [deg/s^k] the smallest v, a or j limit

//! Five-value options: limits, then boundary conditions (BoundaryConditions' fields).
constexpr JointOption kLimitOptions[] = {
    {"vmax", "deg/s", "Velocity limit per joint [deg/s] (default: the robot's).", {kMinLimit, kMaxVelocityDegS}},
    {"amax", "deg/s^2", "Acceleration limit per joint [deg/s^2] (default: the robot's).", {kMinLimit, kMaxAccelDegS2}},
    {"jmax", "deg/s^3", "Jerk limit per joint [deg/s^3] (default: the robot's).", {kMinLimit, kMaxJerkDegS3}},
};
constexpr JointOption kBoundaryOptions[] = {
    {"v0", "deg/s", "Start velocity per joint [deg/s].", {-kMaxVelocityDegS, kMaxVelocityDegS}},
    {"vf", "deg/s", "End velocity per joint [deg/s].", {-kMaxVelocityDegS, kMaxVelocityDegS}},
    {"a0", "deg/s^2", "Start acceleration per joint [deg/s^2].", {-kMaxAccelDegS2, kMaxAccelDegS2}},
    {"af", "deg/s^2", "End acceleration per joint [deg/s^2].", {-kMaxAccelDegS2, kMaxAccelDegS2}},
    {"j0", "deg/s^3", "Start jerk per joint [deg/s^3].", {-kMaxJerkDegS3, kMaxJerkDegS3}},
    {"jf", "deg/s^3", "End jerk per joint [deg/s^3].", {-kMaxJerkDegS3, kMaxJerkDegS3}},
    {"s0", "deg/s^4", "Start snap per joint [deg/s^4].", {-kMaxSnapDegS4, kMaxSnapDegS4}},
    {"sf", "deg/s^4", "End snap per joint [deg/s^4].", {-kMaxSnapDegS4, kMaxSnapDegS4}},
};

void addJointOption(QCommandLineParser &parser, const JointOption &option)
{
    parser.addOption({QString::fromLatin1(option.name), QString::fromLatin1(option.help),
                      QStringLiteral("J1,...,J5")});
}

//! Reads a five-value option into `target` when it is set.
VoidResult readJointOption(const QCommandLineParser &parser, const JointOption &option, JointVector &target)
{
    const QString name = QString::fromLatin1(option.name);
    if (!parser.isSet(name))
        return Done{};
    const auto values = parseJointList(parser.value(name), name, QString::fromLatin1(option.unit), option.range);
    if (!values)
        return values.error();
    target = *values;
    return Done{};
}

} // namespace

void addMoveOptions(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("from"), QStringLiteral("Start angles [deg]."), QStringLiteral("J1,...,J5")});
    parser.addOption({QStringLiteral("to"), QStringLiteral("Goal angles [deg]."), QStringLiteral("J1,...,J5")});
    parser.addOption({QStringLiteral("duration"), QStringLiteral("Duration [s]; omitted = shortest within the limits."), QStringLiteral("s")});
    for (const JointOption &option : kLimitOptions)
        addJointOption(parser, option);
    for (const JointOption &option : kBoundaryOptions)
        addJointOption(parser, option);
}

Result<TrajectoryInput> moveFromOptions(const QCommandLineParser &parser, const RobotModel &model,
                                        const ProfileSpec &profile, JointCheck check)
{
    TrajectoryInput input;
    input.profile = profile;
    input.limits = model.limits;
    if (check == JointCheck::NoLimits) {
        for (JointLimits &limit : input.limits) {
            limit.minDeg = -kMaxAbsAngleDeg;
            limit.maxDeg = kMaxAbsAngleDeg;
        }
    }
    for (const char *name : {"from", "to"}) {
        const QString option = QString::fromLatin1(name);
        if (!parser.isSet(option))
            return Error{ErrorCode::InvalidArgument, QStringLiteral("--%1 is required (five angles in deg)").arg(option).toStdString()};
        const auto joints = parseJointAngles(parser.value(option), option, model, check);
        if (!joints)
            return joints.error();
        (option == QLatin1String("from") ? input.startDeg : input.goalDeg) = *joints;
    }
    if (parser.isSet(QStringLiteral("duration"))) {
        const auto duration = parseNumber(parser.value(QStringLiteral("duration")), QStringLiteral("duration"),
                                          QStringLiteral("s"), kDurationRange);
        if (!duration)
            return duration.error();
        input.durationS = *duration;
    }

    JointVector limits[3];
    for (int joint = 0; joint < kJointCount; ++joint) {
        limits[0][joint] = model.limits[std::size_t(joint)].maxVelocityDegS;
        limits[1][joint] = model.limits[std::size_t(joint)].maxAccelDegS2;
        limits[2][joint] = model.limits[std::size_t(joint)].maxJerkDegS3;
    }
    for (int k = 0; k < 3; ++k) {
        if (const VoidResult read = readJointOption(parser, kLimitOptions[k], limits[k]); !read)
            return read.error();
    }
    for (int joint = 0; joint < kJointCount; ++joint) {
        JointLimits &limit = input.limits[std::size_t(joint)];
        limit.maxVelocityDegS = limits[0][joint];
        limit.maxAccelDegS2 = limits[1][joint];
        limit.maxJerkDegS3 = limits[2][joint];
    }

    BoundaryConditions &b = input.boundary;
    JointVector *targets[] = {&b.v0, &b.vf, &b.a0, &b.af, &b.j0, &b.jf, &b.s0, &b.sf};
    for (std::size_t k = 0; k < std::size(kBoundaryOptions); ++k) {
        if (const VoidResult read = readJointOption(parser, kBoundaryOptions[k], *targets[k]); !read)
            return read.error();
    }
    return input;
}

Result<Trajectory> planFromOptions(const QCommandLineParser &parser, const QString &profileName, JointCheck check)
{
    const auto profile = parseProfile(profileName.toStdString());
    if (!profile)
        return profile.error();
    const auto model = robotFromOptions(parser);
    if (!model)
        return model.error();
    const auto input = moveFromOptions(parser, *model, *profile, check);
    if (!input)
        return input.error();
    Result<Trajectory> trajectory = planTrajectory(*input);
    if (trajectory && trajectory->durationS() > kMaxDurationS) {
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("the move takes %1 s within the limits; at most %2 s: raise --vmax, --amax or --jmax")
                         .arg(trajectory->durationS(), 0, 'g', 6)
                         .arg(kMaxDurationS)
                         .toStdString()};
    }
    return trajectory;
}

} // namespace spoonbot::cli
