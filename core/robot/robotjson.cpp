#include "robot/robotjson.h"

#include "common/numberformat.h"
#include "robot/robotvalidation.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <initializer_list>
#include <string>

namespace spoonbot {

namespace {

Error invalid(const std::string &path, const std::string &what, int joint = -1)
{
    return Error{ErrorCode::ConfigInvalid, path + " " + what, joint};
}

const char *typeName(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "a boolean";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "missing";
}

//! Every read runs (each fills its own field); the first failure is the one reported.
VoidResult firstError(std::initializer_list<VoidResult> all)
{
    for (const VoidResult &s : all) {
        if (!s)
            return s;
    }
    return Done{};
}

std::string child(const std::string &path, const char *key)
{
    return path.empty() ? std::string(key) : path + "." + key;
}

//! Rejects unknown keys so that a misspelt field is reported, not silently ignored.
VoidResult onlyKeys(const QJsonObject &obj, const std::string &path, std::initializer_list<const char *> known,
                int joint = -1)
{
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool isKnown = it.key() == QLatin1String("note");
        for (const char *key : known)
            isKnown = isKnown || it.key() == QLatin1String(key);
        if (!isKnown)
            return invalid(child(path, it.key().toStdString().c_str()), "is not a known field", joint);
    }
    return Done{};
}

VoidResult readValue(const QJsonObject &obj, const std::string &path, const char *key, QJsonValue::Type type,
                 const std::string &expected, QJsonValue &out, int joint)
{
    out = obj.value(QLatin1String(key));
    if (out.type() == type)
        return Done{};
    const std::string state = out.isUndefined() ? "is missing" : std::string("is ") + typeName(out);
    return invalid(child(path, key), state + "; must be " + expected, joint);
}

VoidResult readNumber(const QJsonObject &obj, const std::string &path, const char *key, const char *unit,
                  double &out, int joint = -1)
{
    QJsonValue value;
    if (auto s = readValue(obj, path, key, QJsonValue::Double, std::string("a number [") + unit + "]", value, joint);
        !s)
        return s;
    out = value.toDouble();
    return Done{};
}

VoidResult readObject(const QJsonObject &obj, const std::string &path, const char *key, QJsonObject &out,
                  int joint = -1)
{
    QJsonValue value;
    if (auto s = readValue(obj, path, key, QJsonValue::Object, "an object", value, joint); !s)
        return s;
    out = value.toObject();
    return Done{};
}

//! An object field whose keys must all be known.
VoidResult readSection(const QJsonObject &obj, const std::string &path, const char *key,
                   std::initializer_list<const char *> known, QJsonObject &out, int joint)
{
    if (auto s = readObject(obj, path, key, out, joint); !s)
        return s;
    return onlyKeys(out, child(path, key), known, joint);
}

VoidResult readVector3(const QJsonObject &obj, const std::string &path, const char *key, const char *unit,
                   Eigen::Vector3d &out)
{
    const std::string expected = std::string("an array of 3 numbers [") + unit + "]";
    QJsonValue value;
    if (auto s = readValue(obj, path, key, QJsonValue::Array, expected, value, -1); !s)
        return s;
    const QJsonArray array = value.toArray();
    if (array.size() != 3)
        return invalid(child(path, key), "has " + std::to_string(array.size()) + " elements; must be " + expected);
    for (int i = 0; i < 3; ++i) {
        if (!array[i].isDouble())
            return invalid(child(path, key) + "[" + std::to_string(i) + "]",
                           std::string("is ") + typeName(array[i]) + "; must be a number [" + unit + "]");
        out[i] = array[i].toDouble();
    }
    return Done{};
}

VoidResult readJoint(const QJsonObject &obj, const std::string &path, int i, RobotModel &model)
{
    const auto at = static_cast<std::size_t>(i);
    if (auto s = onlyKeys(obj, path, {"dh", "limits", "servo", "home_deg"}, i); !s)
        return s;

    QJsonObject dh;
    DhRow &row = model.dh[at];
    const std::string dhPath = path + ".dh";
    if (auto s = readSection(obj, path, "dh", {"a_mm", "alpha_deg", "d_mm", "theta_offset_deg"}, dh, i); !s)
        return s;
    if (auto s = firstError({readNumber(dh, dhPath, "a_mm", "mm", row.aMm, i),
                             readNumber(dh, dhPath, "alpha_deg", "deg", row.alphaDeg, i),
                             readNumber(dh, dhPath, "d_mm", "mm", row.dMm, i),
                             readNumber(dh, dhPath, "theta_offset_deg", "deg", row.thetaOffsetDeg, i)}); !s)
        return s;

    QJsonObject limits;
    JointLimits &lim = model.limits[at];
    const std::string limPath = path + ".limits";
    if (auto s = readSection(obj, path, "limits",
                             {"min_deg", "max_deg", "max_velocity_deg_s", "max_accel_deg_s2", "max_jerk_deg_s3"},
                             limits, i);
        !s)
        return s;
    if (auto s = firstError({readNumber(limits, limPath, "min_deg", "deg", lim.minDeg, i),
                             readNumber(limits, limPath, "max_deg", "deg", lim.maxDeg, i),
                             readNumber(limits, limPath, "max_velocity_deg_s", "deg/s", lim.maxVelocityDegS, i),
                             readNumber(limits, limPath, "max_accel_deg_s2", "deg/s^2", lim.maxAccelDegS2, i),
                             readNumber(limits, limPath, "max_jerk_deg_s3", "deg/s^3", lim.maxJerkDegS3, i)}); !s)
        return s;

    QJsonObject servo;
    ServoCalibration &cal = model.calibration[at];
    const std::string servoPath = path + ".servo";
    double direction = 0.0;
    if (auto s = readSection(obj, path, "servo",
                             {"zero_pulse_us", "us_per_deg", "direction", "min_pulse_us", "max_pulse_us"}, servo,
                             i);
        !s)
        return s;
    if (auto s = firstError({readNumber(servo, servoPath, "zero_pulse_us", "us", cal.zeroPulseUs, i),
                             readNumber(servo, servoPath, "us_per_deg", "us/deg", cal.usPerDeg, i),
                             readNumber(servo, servoPath, "direction", "1 or -1", direction, i),
                             readNumber(servo, servoPath, "min_pulse_us", "us", cal.minPulseUs, i),
                             readNumber(servo, servoPath, "max_pulse_us", "us", cal.maxPulseUs, i)}); !s)
        return s;
    if (direction != 1.0 && direction != -1.0)
        return invalid(servoPath + ".direction", "is " + formatNumber(direction) + "; must be 1 or -1", i);
    cal.direction = static_cast<int>(direction);

    return readNumber(obj, path, "home_deg", "deg", model.homeDeg[i], i);
}

VoidResult readModel(const QJsonObject &root, RobotModel &model)
{
    double version = 0.0;
    if (auto s = readNumber(root, "", "schema_version", "1", version); !s)
        return s;
    if (version != kRobotSchemaVersion)
        return invalid("schema_version", "is " + formatNumber(version) + "; this build reads "
                                             + std::to_string(kRobotSchemaVersion));
    if (auto s = onlyKeys(root, "", {"schema_version", "name", "joints", "tool"}); !s)
        return s;

    QJsonValue name;
    if (auto s = readValue(root, "", "name", QJsonValue::String, "a string", name, -1); !s)
        return s;
    model.name = name.toString().toStdString();

    QJsonValue joints;
    if (auto s = readValue(root, "", "joints", QJsonValue::Array, "an array of 5 joints", joints, -1); !s)
        return s;
    const QJsonArray jointArray = joints.toArray();
    if (jointArray.size() != kJointCount)
        return invalid("joints", "has " + std::to_string(jointArray.size()) + " entries; must have "
                                     + std::to_string(kJointCount));
    for (int i = 0; i < kJointCount; ++i) {
        const std::string path = "joints[" + std::to_string(i) + "]";
        if (!jointArray[i].isObject())
            return invalid(path, std::string("is ") + typeName(jointArray[i]) + "; must be an object", i);
        if (auto s = readJoint(jointArray[i].toObject(), path, i, model); !s)
            return s;
    }

    QJsonObject tool;
    if (auto s = readSection(root, "", "tool", {"tip_mm", "up_normal", "forward"}, tool, -1); !s)
        return s;
    if (auto s = firstError({readVector3(tool, "tool", "tip_mm", "mm", model.tool.tipMm),
                             readVector3(tool, "tool", "up_normal", "unit vector", model.tool.upNormal),
                             readVector3(tool, "tool", "forward", "unit vector", model.tool.forward)}); !s)
        return s;
    return Done{};
}

QJsonArray toArray(const Eigen::Vector3d &v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

} // namespace

Result<RobotModel> parseRobotModel(const QByteArray &json)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return Error{ErrorCode::ConfigInvalid, "robot file is not valid JSON at byte "
                                                   + std::to_string(parseError.offset) + ": "
                                                   + parseError.errorString().toStdString()};
    if (!doc.isObject())
        return Error{ErrorCode::ConfigInvalid, "robot file must be a JSON object"};

    RobotModel model;
    if (auto s = readModel(doc.object(), model); !s)
        return s.error();
    if (auto s = validateRobotModel(model); !s)
        return s.error();
    return model;
}

QByteArray robotModelToJson(const RobotModel &model)
{
    QJsonArray joints;
    for (int i = 0; i < kJointCount; ++i) {
        const auto at = static_cast<std::size_t>(i);
        const DhRow &dh = model.dh[at];
        const JointLimits &lim = model.limits[at];
        const ServoCalibration &cal = model.calibration[at];
        joints.append(QJsonObject{
            {"dh", QJsonObject{{"a_mm", dh.aMm},
                               {"alpha_deg", dh.alphaDeg},
                               {"d_mm", dh.dMm},
                               {"theta_offset_deg", dh.thetaOffsetDeg}}},
            {"limits", QJsonObject{{"min_deg", lim.minDeg},
                                   {"max_deg", lim.maxDeg},
                                   {"max_velocity_deg_s", lim.maxVelocityDegS},
                                   {"max_accel_deg_s2", lim.maxAccelDegS2},
                                   {"max_jerk_deg_s3", lim.maxJerkDegS3}}},
            {"servo", QJsonObject{{"zero_pulse_us", cal.zeroPulseUs},
                                  {"us_per_deg", cal.usPerDeg},
                                  {"direction", cal.direction},
                                  {"min_pulse_us", cal.minPulseUs},
                                  {"max_pulse_us", cal.maxPulseUs}}},
            {"home_deg", model.homeDeg[i]},
        });
    }
    const QJsonObject root{
        {"schema_version", kRobotSchemaVersion},
        {"name", QString::fromStdString(model.name)},
        {"joints", joints},
        {"tool", QJsonObject{{"tip_mm", toArray(model.tool.tipMm)},
                             {"up_normal", toArray(model.tool.upNormal)},
                             {"forward", toArray(model.tool.forward)}}},
    };
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

} // namespace spoonbot
