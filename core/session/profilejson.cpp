#include "session/profilejson.h"

#include "cycle/posesfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace spoonbot::session {

namespace {

QString bowlKey(int bowl) { return QStringLiteral("bowl_%1").arg(bowl + 1); }

//! The taught joint angles of a pose, or an error naming it if it was given as a tip pose.
Result<JointVector> joints(const TaughtPose &pose, const QString &field)
{
    if (pose.jointsDeg)
        return *pose.jointsDeg;
    return Error{ErrorCode::ConfigInvalid,
                 field.toStdString() + " has no joints_deg; a user profile stores the taught joint angles [deg]"};
}

} // namespace

Result<UserProfile> parseUserProfile(const QByteArray &json, const QString &fallbackName)
{
    Result<PosesFile> file = parsePosesFile(json);
    if (!file)
        return file.error();
    const QJsonObject meta = QJsonDocument::fromJson(json).object().value(QStringLiteral("profile")).toObject();
    const bool hasTaughtList = meta.contains(QStringLiteral("taught"));
    QStringList taught;
    for (const QJsonValue &v : meta.value(QStringLiteral("taught")).toArray())
        taught.append(v.toString());
    const auto isTaught = [&](const QString &key) { return !hasTaughtList || taught.contains(key); };

    UserProfile profile;
    profile.name = meta.value(QStringLiteral("name")).toString(fallbackName);
    if (isTaught(QStringLiteral("home"))) {
        Result<JointVector> q = joints(file->poses.home, QStringLiteral("home"));
        if (!q)
            return q.error();
        profile.homeDeg = *q;
    }
    if (isTaught(QStringLiteral("mouth"))) {
        Result<JointVector> q = joints(file->poses.mouth, QStringLiteral("mouth"));
        if (!q)
            return q.error();
        profile.mouthDeg = *q;
    }
    const int bowls = std::min(kBowlCount, static_cast<int>(file->poses.bowls.size()));
    for (int b = 0; b < bowls; ++b) {
        const BowlPose &in = file->poses.bowls[static_cast<std::size_t>(b)];
        BowlPose &out = profile.bowls[static_cast<std::size_t>(b)];
        out = BowlPose{TaughtPose{}, in.dipDepthMm, in.scoopLengthMm}; // joint angles only, below
        if (isTaught(bowlKey(b))) {
            Result<JointVector> q = joints(in.above, QStringLiteral("bowls[%1].pose").arg(b));
            if (!q)
                return q.error();
            out.above.jointsDeg = *q;
        }
    }
    if (const QJsonValue rest = meta.value(QStringLiteral("rest_deg")); !rest.isUndefined()) {
        const QJsonArray angles = rest.toArray();
        if (angles.size() != kJointCount) {
            return Error{ErrorCode::ConfigInvalid, "profile.rest_deg must hold " + std::to_string(kJointCount)
                                                       + " joint angles [deg]; it holds " + std::to_string(angles.size())};
        }
        JointVector q;
        for (int j = 0; j < kJointCount; ++j)
            q[j] = angles[j].toDouble();
        profile.restDeg = q;
    }
    profile.parameters = file->parameters;
    profile.doneEndsWait = meta.value(QStringLiteral("done_ends_wait")).toBool(false);
    return profile;
}

QByteArray userProfileToJson(const UserProfile &profile)
{
    const JointVector placeholder = profile.homeDeg.value_or(JointVector::Zero());
    QJsonArray taught;
    PosesFile file;
    file.parameters = profile.parameters;
    file.poses.home.jointsDeg = placeholder;
    if (profile.homeDeg)
        taught.append(QStringLiteral("home"));
    for (int b = 0; b < kBowlCount; ++b) {
        const BowlPose &in = profile.bowls[static_cast<std::size_t>(b)];
        BowlPose &out = file.poses.bowls.emplace_back(in);
        out.above.jointsDeg = in.above.jointsDeg.value_or(placeholder);
        if (in.above.jointsDeg)
            taught.append(bowlKey(b));
    }
    file.poses.mouth.jointsDeg = profile.mouthDeg.value_or(placeholder);
    if (profile.mouthDeg)
        taught.append(QStringLiteral("mouth"));

    QJsonObject root = QJsonDocument::fromJson(posesFileToJson(file)).object();
    QJsonObject meta{{QStringLiteral("name"), profile.name}, {QStringLiteral("taught"), taught},
                     {QStringLiteral("done_ends_wait"), profile.doneEndsWait}};
    if (profile.restDeg) {
        QJsonArray rest;
        for (int j = 0; j < kJointCount; ++j)
            rest.append((*profile.restDeg)[j]);
        meta.insert(QStringLiteral("rest_deg"), rest);
    }
    root.insert(QStringLiteral("profile"), meta);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

} // namespace spoonbot::session
