#include "cycle/posesfile.h"

#include "storage/atomicfile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <tuple>

namespace spoonbot {

namespace {

Error invalid(const QString &message) { return Error{ErrorCode::ConfigInvalid, message.toStdString()}; }

Result<double> number(const QJsonObject &o, const QString &key, const QString &path, const char *unit)
{
    const QJsonValue v = o.value(key);
    if (!v.isDouble())
        return invalid(QStringLiteral("%1.%2 is %3; must be a number [%4]")
                           .arg(path, key, v.isUndefined() ? QStringLiteral("missing") : QStringLiteral("not a number"),
                                QString::fromLatin1(unit)));
    return v.toDouble();
}

//! Writes the optional number o[key] into `out`, or an error.
VoidResult optionalNumber(const QJsonObject &o, const QString &key, const QString &path, const char *unit, double &out)
{
    if (!o.contains(key))
        return Done{};
    Result<double> v = number(o, key, path, unit);
    if (!v)
        return v.error();
    out = *v;
    return Done{};
}

Result<std::vector<double>> numbers(const QJsonObject &o, const QString &key, const QString &path, int count,
                                    const char *unit)
{
    const QJsonArray a = o.value(key).toArray();
    if (!o.value(key).isArray() || a.size() != count) {
        return invalid(QStringLiteral("%1.%2 must be an array of %3 numbers [%4]")
                           .arg(path, key).arg(count).arg(QString::fromLatin1(unit)));
    }
    std::vector<double> out;
    for (const QJsonValue &v : a) {
        if (!v.isDouble())
            return invalid(QStringLiteral("%1.%2 must hold only numbers [%3]").arg(path, key, QString::fromLatin1(unit)));
        out.push_back(v.toDouble());
    }
    return out;
}

Result<TaughtPose> pose(const QJsonValue &value, const QString &path)
{
    if (!value.isObject())
        return invalid(QStringLiteral("%1 is missing; must be an object with joints_deg or tip_mm").arg(path));
    const QJsonObject o = value.toObject();
    TaughtPose p;
    if (o.contains(QStringLiteral("joints_deg"))) {
        Result<std::vector<double>> q = numbers(o, QStringLiteral("joints_deg"), path, kJointCount, "deg");
        if (!q)
            return q.error();
        p.jointsDeg = Eigen::Map<const JointVector>(q->data());
        return p;
    }
    Result<std::vector<double>> tip = numbers(o, QStringLiteral("tip_mm"), path, 3, "mm");
    if (!tip)
        return tip.error();
    Result<double> pitch = number(o, QStringLiteral("pitch_deg"), path, "deg");
    if (!pitch)
        return pitch.error();
    p.tip = SpoonTarget{Eigen::Vector3d((*tip)[0], (*tip)[1], (*tip)[2]), *pitch};
    return p;
}

VoidResult parameters(const QJsonObject &o, CycleParameters &p)
{
    const QString path = QStringLiteral("parameters");
    const auto text = [&](const char *key, const auto &parse, auto &out) -> VoidResult {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return Done{};
        if (!v.isString())
            return invalid(QStringLiteral("%1.%2 must be a string").arg(path, QLatin1String(key)));
        auto parsed = parse(v.toString().toStdString());
        if (!parsed)
            return invalid(QStringLiteral("%1.%2: %3").arg(path, QLatin1String(key), QString::fromStdString(parsed.error().message)));
        out = *parsed;
        return Done{};
    };
    if (VoidResult s = text("profile", parseProfile, p.profile); !s)
        return s;
    if (VoidResult s = text("preset", parseSpeedPreset, p.preset); !s)
        return s;
    if (VoidResult s = text("mode", parseViaMode, p.mode); !s)
        return s;
    const std::array<std::tuple<const char *, const char *, double *>, 6> fields{{
        {"approach_distance_mm", "mm", &p.approachDistanceMm},
        {"approach_speed_mm_s", "mm/s", &p.approachSpeedMmS},
        {"approach_accel_mm_s2", "mm/s^2", &p.approachAccelMmS2},
        {"dwell_s", "s", &p.dwellS},
        {"max_tilt_deg", "deg", &p.maxTiltDeg},
        {"max_spill_angle_deg", "deg", &p.maxSpillAngleDeg},
    }};
    for (const auto &[key, unit, out] : fields) {
        if (VoidResult s = optionalNumber(o, QLatin1String(key), path, unit, *out); !s)
            return s;
    }
    double bowl = p.bowl;
    if (VoidResult s = optionalNumber(o, QStringLiteral("bowl"), path, "index", bowl); !s)
        return s;
    if (bowl != std::floor(bowl) || bowl < 0)
        return invalid(QStringLiteral("parameters.bowl is %1; must be a 0-based index").arg(bowl));
    p.bowl = static_cast<int>(bowl);
    return Done{};
}

QJsonValue poseToJson(const TaughtPose &p)
{
    QJsonObject o;
    if (p.jointsDeg) {
        QJsonArray q;
        for (int j = 0; j < kJointCount; ++j)
            q.append((*p.jointsDeg)[j]);
        o.insert(QStringLiteral("joints_deg"), q);
    } else {
        o.insert(QStringLiteral("tip_mm"), QJsonArray{p.tip.tipMm.x(), p.tip.tipMm.y(), p.tip.tipMm.z()});
        o.insert(QStringLiteral("pitch_deg"), p.tip.pitchDeg);
    }
    return o;
}

} // namespace

Result<PosesFile> parsePosesFile(const QByteArray &json)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (doc.isNull())
        return invalid(QStringLiteral("not JSON: %1 at byte %2").arg(error.errorString()).arg(error.offset));
    const QJsonObject root = doc.object();
    const QJsonValue version = root.value(QStringLiteral("schema_version"));
    if (version.toInt(-1) != kPosesSchemaVersion) {
        return invalid(QStringLiteral("schema_version is %1; this build reads %2")
                           .arg(version.isUndefined() ? QStringLiteral("missing") : version.toVariant().toString())
                           .arg(kPosesSchemaVersion));
    }
    PosesFile file;
    Result<TaughtPose> home = pose(root.value(QStringLiteral("home")), QStringLiteral("home"));
    if (!home)
        return home.error();
    file.poses.home = *home;
    Result<TaughtPose> mouth = pose(root.value(QStringLiteral("mouth")), QStringLiteral("mouth"));
    if (!mouth)
        return mouth.error();
    file.poses.mouth = *mouth;
    const QJsonArray bowls = root.value(QStringLiteral("bowls")).toArray();
    if (bowls.isEmpty())
        return invalid(QStringLiteral("bowls is missing or empty; must be an array of at least one bowl"));
    for (int i = 0; i < bowls.size(); ++i) {
        const QString path = QStringLiteral("bowls[%1]").arg(i);
        const QJsonObject b = bowls.at(i).toObject();
        Result<TaughtPose> above = pose(b.value(QStringLiteral("pose")), path + QStringLiteral(".pose"));
        if (!above)
            return above.error();
        Result<double> dip = number(b, QStringLiteral("dip_depth_mm"), path, "mm");
        if (!dip)
            return dip.error();
        Result<double> scoop = number(b, QStringLiteral("scoop_length_mm"), path, "mm");
        if (!scoop)
            return scoop.error();
        file.poses.bowls.push_back(BowlPose{*above, *dip, *scoop});
    }
    if (VoidResult s = parameters(root.value(QStringLiteral("parameters")).toObject(), file.parameters); !s)
        return s.error();
    return file;
}

QByteArray posesFileToJson(const PosesFile &file)
{
    QJsonObject root;
    root.insert(QStringLiteral("schema_version"), kPosesSchemaVersion);
    root.insert(QStringLiteral("home"), poseToJson(file.poses.home));
    QJsonArray bowls;
    for (const BowlPose &b : file.poses.bowls) {
        bowls.append(QJsonObject{{QStringLiteral("pose"), poseToJson(b.above)},
                                 {QStringLiteral("dip_depth_mm"), b.dipDepthMm},
                                 {QStringLiteral("scoop_length_mm"), b.scoopLengthMm}});
    }
    root.insert(QStringLiteral("bowls"), bowls);
    root.insert(QStringLiteral("mouth"), poseToJson(file.poses.mouth));
    const CycleParameters &p = file.parameters;
    root.insert(QStringLiteral("parameters"),
                QJsonObject{{QStringLiteral("profile"), QString::fromStdString(toString(p.profile))},
                            {QStringLiteral("preset"), QString::fromLatin1(presetName(p.preset))},
                            {QStringLiteral("mode"), QString::fromLatin1(viaModeName(p.mode))},
                            {QStringLiteral("approach_distance_mm"), p.approachDistanceMm},
                            {QStringLiteral("approach_speed_mm_s"), p.approachSpeedMmS},
                            {QStringLiteral("approach_accel_mm_s2"), p.approachAccelMmS2},
                            {QStringLiteral("dwell_s"), p.dwellS},
                            {QStringLiteral("bowl"), p.bowl},
                            {QStringLiteral("max_tilt_deg"), p.maxTiltDeg},
                            {QStringLiteral("max_spill_angle_deg"), p.maxSpillAngleDeg}});
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<PosesFile> loadPosesFile(const QString &path)
{
    removeStaleSaveFiles(path);
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Error{ErrorCode::Io, (path + QStringLiteral(": cannot read: ") + f.errorString()).toStdString()};
    if (f.size() > kMaxPosesFileBytes) {
        return Error{ErrorCode::Io, (path + QStringLiteral(": %1 bytes; at most %2").arg(f.size()).arg(kMaxPosesFileBytes))
                                        .toStdString()};
    }
    Result<PosesFile> file = parsePosesFile(f.readAll());
    if (!file)
        return Error{file.error().code, path.toStdString() + ": " + file.error().message};
    return file;
}

VoidResult savePosesFile(const PosesFile &file, const QString &path)
{
    return writeFileAtomically(path, posesFileToJson(file), QStringLiteral("the poses file"));
}

} // namespace spoonbot
