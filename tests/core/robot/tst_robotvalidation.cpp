// Every kind of bad robot file is rejected with the field path, value and unit.

#include "common/testmain.h"
#include "robot/robotconfig.h"
#include "robot/robotjson.h"
#include "robot/robotvalidation.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest/QtTest>

#include <cmath>
#include <limits>

using namespace spoonbot;

namespace {

// Compare the stable names: a failure then prints "joint_limit" rather than a number.
QString codeOf(const Error &error)
{
    return QString::fromLatin1(errorCodeName(error.code));
}

QJsonValue parseValue(const QByteArray &json)
{
    return QJsonDocument::fromJson("[" + json + "]").array().at(0);
}

//! Sets (or with an empty valueJson removes) the value at a path like "joints/2/limits/max_deg".
QJsonValue edited(QJsonValue node, QStringList path, const QByteArray &valueJson)
{
    const QString key = path.takeFirst();
    bool isIndex = false;
    const int index = key.toInt(&isIndex);
    if (isIndex) {
        QJsonArray array = node.toArray();
        if (path.isEmpty() && valueJson.isEmpty())
            array.removeAt(index);
        else
            array[index] = path.isEmpty() ? parseValue(valueJson) : edited(array[index], path, valueJson);
        return array;
    }
    QJsonObject obj = node.toObject();
    if (path.isEmpty() && valueJson.isEmpty())
        obj.remove(key);
    else
        obj[key] = path.isEmpty() ? parseValue(valueJson) : edited(obj[key], path, valueJson);
    return obj;
}

QByteArray defaultJson()
{
    defaultRobotModel(); // registers the resource
    QFile file(kDefaultRobotResource);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestRobotValidation : public QObject
{
    Q_OBJECT

private slots:
    void defaultResourceParses()
    {
        const Result<RobotModel> m = parseRobotModel(defaultJson());
        QVERIFY2(m.ok(), m.error().message.c_str());
        QCOMPARE(m->name, std::string("Parikh 5-DOF feeding arm"));
    }

    void badFileNamesTheField_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QByteArray>("valueJson");
        QTest::addColumn<int>("joint");
        QTest::addColumn<QString>("expected");

        QTest::newRow("negative velocity") << "joints/2/limits/max_velocity_deg_s" << QByteArray("-3") << 2
                                           << "joints[2].limits.max_velocity_deg_s is -3 deg/s; must be > 0";
        QTest::newRow("missing max") << "joints/2/limits/max_deg" << QByteArray() << 2
                                     << "joints[2].limits.max_deg is missing; must be a number [deg]";
        QTest::newRow("string length") << "joints/1/dh/a_mm" << QByteArray("\"140\"") << 1
                                       << "joints[1].dh.a_mm is a string; must be a number [mm]";
        QTest::newRow("null offset") << "joints/4/dh/theta_offset_deg" << QByteArray("null") << 4
                                     << "joints[4].dh.theta_offset_deg is null";
        QTest::newRow("min above max") << "joints/0/limits/min_deg" << QByteArray("190") << 0
                                       << "joints[0].limits.min_deg is 190 deg; must be < max_deg (185 deg)";
        QTest::newRow("min equals max") << "joints/3/limits/min_deg" << QByteArray("90") << 3
                                        << "joints[3].limits.min_deg is 90 deg; must be < max_deg";
        QTest::newRow("range over 360") << "joints/0/limits/min_deg" << QByteArray("-200") << 0
                                        << "joints[0].limits.max_deg is 185 deg; the range from min_deg (-200 deg)";
        // What CONFIG cannot carry is refused, not changed on the way to the firmware.
        QTest::newRow("velocity beyond the wire") << "joints/2/limits/max_velocity_deg_s" << QByteArray("800") << 2
            << "joints[2].limits.max_velocity_deg_s is 800 deg/s; the firmware accepts 0.5 to 600 deg/s";
        QTest::newRow("velocity below the wire") << "joints/1/limits/max_velocity_deg_s" << QByteArray("0.2") << 1
            << "joints[1].limits.max_velocity_deg_s is 0.2 deg/s; the firmware accepts 0.5 to 600 deg/s";
        QTest::newRow("pulse below the firmware") << "joints/1/servo/min_pulse_us" << QByteArray("300") << 1
            << "joints[1].servo.min_pulse_us is 300 us; the firmware accepts 400 to 2600 us";
        QTest::newRow("pulse above the firmware") << "joints/3/servo/max_pulse_us" << QByteArray("2700") << 3
            << "joints[3].servo.max_pulse_us is 2700 us; the firmware accepts 400 to 2600 us";
        QTest::newRow("zero accel") << "joints/1/limits/max_accel_deg_s2" << QByteArray("0") << 1
                                    << "joints[1].limits.max_accel_deg_s2 is 0 deg/s^2; must be > 0";
        QTest::newRow("negative jerk") << "joints/4/limits/max_jerk_deg_s3" << QByteArray("-1e4") << 4
                                       << "joints[4].limits.max_jerk_deg_s3 is -10000 deg/s^3; must be > 0";
        QTest::newRow("home outside") << "joints/4/home_deg" << QByteArray("60") << 4
                                      << "joints[4].home_deg is 60 deg; must be within [-135, 45] deg";
        QTest::newRow("zero us per deg") << "joints/2/servo/us_per_deg" << QByteArray("0") << 2
                                         << "joints[2].servo.us_per_deg is 0 us/deg; must be > 0";
        QTest::newRow("pulse beyond servo") << "joints/3/servo/us_per_deg" << QByteArray("12") << 3
                                            << "joints[3].servo maps limits.min_deg (-90 deg) to 420 us; "
                                               "must be within [500, 2500] us";
        QTest::newRow("direction 0") << "joints/1/servo/direction" << QByteArray("0") << 1
                                     << "joints[1].servo.direction is 0; must be 1 or -1";
        QTest::newRow("pulse range inverted") << "joints/2/servo/min_pulse_us" << QByteArray("2600") << 2
                                              << "joints[2].servo.min_pulse_us is 2600 us; must be < max_pulse_us";
        QTest::newRow("misspelt field") << "joints/2/limits/max_velocty_deg_s" << QByteArray("100") << 2
                                        << "joints[2].limits.max_velocty_deg_s is not a known field";
        QTest::newRow("dh not object") << "joints/0/dh" << QByteArray("[0, -90, 50]") << 0
                                       << "joints[0].dh is an array; must be an object";
        QTest::newRow("four joints") << "joints/4" << QByteArray() << -1 << "joints has 4 entries; must have 5";
        QTest::newRow("schema 2") << "schema_version" << QByteArray("2") << -1
                                  << "schema_version is 2; this build reads 1";
        QTest::newRow("no schema") << "schema_version" << QByteArray() << -1 << "schema_version is missing";
        QTest::newRow("empty name") << "name" << QByteArray("\"\"") << -1 << "name is empty";
        QTest::newRow("long normal") << "tool/up_normal" << QByteArray("[0, -2, 0]") << -1
                                     << "tool.up_normal has length 2; must be a unit vector";
        QTest::newRow("parallel forward") << "tool/forward" << QByteArray("[0, 1, 0]") << -1
                                          << "tool.forward is not perpendicular to tool.up_normal (dot product -1)";
        QTest::newRow("short tip") << "tool/tip_mm" << QByteArray("[0, 0]") << -1
                                   << "tool.tip_mm has 2 elements; must be an array of 3 numbers [mm]";
        QTest::newRow("tip text") << "tool/tip_mm/1" << QByteArray("\"0\"") << -1
                                  << "tool.tip_mm[1] is a string; must be a number [mm]";
        QTest::newRow("no tool") << "tool" << QByteArray() << -1 << "tool is missing; must be an object";
    }

    void badFileNamesTheField()
    {
        QFETCH(QString, path);
        QFETCH(QByteArray, valueJson);
        QFETCH(int, joint);
        QFETCH(QString, expected);
        const QJsonValue root = QJsonDocument::fromJson(defaultJson()).object();
        const QJsonValue bad = edited(root, path.split('/'), valueJson);
        const Result<RobotModel> r = parseRobotModel(QJsonDocument(bad.toObject()).toJson());
        QVERIFY(!r.ok());
        QCOMPARE(codeOf(r.error()), QString("config_invalid"));
        QVERIFY2(r.error().message.find(expected.toStdString()) != std::string::npos, r.error().message.c_str());
        QCOMPARE(r.error().joint, joint);
    }

    void malformedJsonIsRejected_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("truncated") << defaultJson().left(200) << "not valid JSON at byte";
        QTest::newRow("empty") << QByteArray() << "not valid JSON";
        QTest::newRow("array") << QByteArray("[1, 2]") << "must be a JSON object";
    }

    void malformedJsonIsRejected()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const Result<RobotModel> r = parseRobotModel(json);
        QCOMPARE(codeOf(r.error()), QString("config_invalid"));
        QVERIFY2(r.error().message.find(expected.toStdString()) != std::string::npos, r.error().message.c_str());
    }

    void nonFiniteFieldsAreRejected()
    {
        // JSON cannot carry NaN, but models built in code can.
        RobotModel m = defaultRobotModel();
        m.dh[3].dMm = std::numeric_limits<double>::quiet_NaN();
        QCOMPARE(validateRobotModel(m).error().message, std::string("joints[3].dh.d_mm is nan mm; must be a finite number"));
        m = defaultRobotModel();
        m.limits[1].maxVelocityDegS = std::numeric_limits<double>::infinity();
        QVERIFY(validateRobotModel(m).error().message.find("joints[1].limits.max_velocity_deg_s is inf deg/s")
                != std::string::npos);
        m = defaultRobotModel();
        m.homeDeg[2] = std::numeric_limits<double>::quiet_NaN();
        QCOMPARE(validateRobotModel(m).error().joint, 2);
    }

    void anglesBeyondWhatConfigCarriesAreRejected()
    {
        // A range under 360 deg can still end past the ±320 deg CONFIG carries.
        RobotModel m = defaultRobotModel();
        m.limits[0].minDeg = 0.0;
        m.limits[0].maxDeg = 330.0;
        const VoidResult s = validateRobotModel(m);
        QVERIFY(!s);
        QCOMPARE(s.error().message, std::string("joints[0].limits.max_deg is 330 deg; the firmware accepts -320 to 320 deg"));
        QCOMPARE(s.error().joint, 0);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestRobotValidation)
#include "tst_robotvalidation.moc"
