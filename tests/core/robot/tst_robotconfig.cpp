// The built-in arm, loading, saving and the last-good store (failed saves: tst_safesaves).

#include "common/testmain.h"
#include "robot/robotconfig.h"
#include "robot/robotconfigstore.h"
#include "robot/robotvalidation.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest/QtTest>

Q_DECLARE_METATYPE(spoonbot::JointVector)

using namespace spoonbot;

namespace {

// Compare the stable names: a failure then prints "joint_limit" rather than a number.
QString codeOf(const Error &error)
{
    return QString::fromLatin1(errorCodeName(error.code));
}

bool sameModel(const RobotModel &a, const RobotModel &b)
{
    bool same = a.name == b.name && a.homeDeg == b.homeDeg && a.tool.tipMm == b.tool.tipMm
                && a.tool.upNormal == b.tool.upNormal && a.tool.forward == b.tool.forward;
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const DhRow &da = a.dh[i], &db = b.dh[i];
        const JointLimits &la = a.limits[i], &lb = b.limits[i];
        const ServoCalibration &ca = a.calibration[i], &cb = b.calibration[i];
        same = same && da.aMm == db.aMm && da.alphaDeg == db.alphaDeg && da.dMm == db.dMm
               && da.thetaOffsetDeg == db.thetaOffsetDeg && la.minDeg == lb.minDeg && la.maxDeg == lb.maxDeg
               && la.maxVelocityDegS == lb.maxVelocityDegS && la.maxAccelDegS2 == lb.maxAccelDegS2
               && la.maxJerkDegS3 == lb.maxJerkDegS3 && ca.zeroPulseUs == cb.zeroPulseUs
               && ca.usPerDeg == cb.usPerDeg && ca.direction == cb.direction && ca.minPulseUs == cb.minPulseUs
               && ca.maxPulseUs == cb.maxPulseUs;
    }
    return same;
}

//! The default arm with every field changed to a value that needs all 17 digits.
RobotModel oddModel()
{
    RobotModel m = defaultRobotModel();
    m.name = "odd arm \u00e9";
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const double k = 1.0 / (3.0 + static_cast<double>(i));
        m.dh[i].aMm += k;
        m.dh[i].dMm += k;
        m.dh[i].thetaOffsetDeg = k;
        m.limits[i].maxVelocityDegS -= k;
        m.limits[i].maxAccelDegS2 += k;
        m.limits[i].maxJerkDegS3 += k;
        m.calibration[i].usPerDeg = 7.0 + k;
        m.calibration[i].direction = i % 2 == 0 ? 1 : -1;
        m.calibration[i].zeroPulseUs = 1500.0 - m.calibration[i].direction * m.calibration[i].usPerDeg
                                                    * 0.5 * (m.limits[i].minDeg + m.limits[i].maxDeg);
        m.homeDeg[i] += k;
    }
    m.tool.tipMm = {12.0 / 7.0, -1.0 / 9.0, 0.0};
    return m;
}

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestRobotConfig : public QObject
{
    Q_OBJECT

private slots:
    void defaultModelIsThePapersArm()
    {
        const RobotModel m = defaultRobotModel();
        QVERIFY(validateRobotModel(m).ok());
        QCOMPARE(m.dh[0].dMm, 50.0);
        QCOMPARE(m.dh[0].alphaDeg, -90.0);
        const double aMm[kJointCount] = {0, 140, 120, 100, 80};
        for (std::size_t i = 0; i < kJointCount; ++i) {
            QCOMPARE(m.dh[i].aMm, aMm[i]);
            QCOMPARE(m.limits[i].maxVelocityDegS, 461.5);
            QVERIFY(m.limits[i].maxAccelDegS2 > 0.0);
            QVERIFY(m.limits[i].maxJerkDegS3 > 0.0);
            if (i > 0)
                QCOMPARE(m.dh[i].alphaDeg, 0.0);
        }
        QCOMPARE(m.tool.tipMm, Eigen::Vector3d::Zero().eval());
    }

    void defaultLimitsHoldThePapersAngles_data()
    {
        QTest::addColumn<JointVector>("qDeg");
        auto row = [](const char *name, double a, double b, double c, double d, double e) {
            JointVector q;
            q << a, b, c, d, e;
            QTest::newRow(name) << q;
        };
        row("Table II initial (pi, pi/2, 0, 0, -pi/2)", 180, 90, 0, 0, -90);
        row("Table II final (pi, 2pi/3, 2pi/9, pi/9, -pi/18)", 180, 120, 40, 20, -10);
        row("Table III initial", -12.5, 120, 0, 0, -101);
        row("Table III final", 0, 76, -69, -6, 0);
        row("Table IV initial", -12.5, 120, 0.5, 0.5, -101);
        row("Table IV final", 0.5, 76, -69, -6, 0.5);
    }

    void defaultLimitsHoldThePapersAngles()
    {
        QFETCH(JointVector, qDeg);
        const RobotModel m = defaultRobotModel();
        for (int i = 0; i < kJointCount; ++i) {
            const JointLimits &l = m.limits[static_cast<std::size_t>(i)];
            QVERIFY2(qDeg[i] >= l.minDeg && qDeg[i] <= l.maxDeg, qPrintable(QString("joint %1").arg(i + 1)));
        }
    }

    void servoPulsesMatchTheCalibration()
    {
        // Joint 1 uses the full 500..2500 us range for -15..185 deg; joint 3 is centred.
        const RobotModel m = defaultRobotModel();
        const ServoCalibration &c1 = m.calibration[0];
        QCOMPARE(c1.zeroPulseUs + c1.usPerDeg * m.limits[0].minDeg, 500.0);
        QCOMPARE(c1.zeroPulseUs + c1.usPerDeg * m.limits[0].maxDeg, 2500.0);
        QCOMPARE(m.calibration[2].zeroPulseUs, 1500.0);
    }

    void saveThenLoadGivesTheSameModel()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("odd.json");
        const RobotModel original = oddModel();
        QVERIFY(validateRobotModel(original).ok());
        QVERIFY(saveRobotModel(original, path).ok());
        const Result<RobotModel> loaded = loadRobotModel(path);
        QVERIFY2(loaded.ok(), loaded.error().message.c_str());
        QVERIFY(sameModel(*loaded, original));
        QVERIFY(!sameModel(*loaded, defaultRobotModel()));
    }

    void saveRefusesAnInvalidModel()
    {
        QTemporaryDir dir;
        RobotModel bad = defaultRobotModel();
        bad.limits[3].maxJerkDegS3 = 0.0;
        const VoidResult s = saveRobotModel(bad, dir.filePath("bad.json"));
        QCOMPARE(codeOf(s.error()), QString("config_invalid"));
        QVERIFY(!QFile::exists(dir.filePath("bad.json")));
    }

    void loadReportsAMissingFileAsIo()
    {
        const Result<RobotModel> r = loadRobotModel("/nonexistent/spoonbot/robot.json");
        QCOMPARE(codeOf(r.error()), QString("io"));
        QVERIFY(r.error().message.find("/nonexistent/spoonbot/robot.json") != std::string::npos);
    }

    void storeKeepsTheLastGoodModel()
    {
        QTemporaryDir dir;
        const QString goodPath = dir.filePath("good.json");
        const QString badPath = dir.filePath("bad.json");
        QVERIFY(saveRobotModel(oddModel(), goodPath).ok());
        QByteArray badJson = readAll(goodPath);
        badJson.replace("\"max_velocity_deg_s\": 461", "\"max_velocity_deg_s\": -461");
        QFile bad(badPath);
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(badJson);
        bad.close();

        RobotConfigStore store;
        QSignalSpy changed(&store, &RobotConfigStore::modelChanged);
        QCOMPARE(store.model().name, defaultRobotModel().name);
        QCOMPARE(store.sourcePath(), QString(kDefaultRobotResource));

        QVERIFY(store.load(goodPath).ok());
        QCOMPARE(changed.count(), 1);
        QVERIFY(sameModel(store.model(), oddModel()));

        const VoidResult s = store.load(badPath);
        QCOMPARE(codeOf(s.error()), QString("config_invalid"));
        QVERIFY2(s.error().message.find("joints[0].limits.max_velocity_deg_s is -461") != std::string::npos,
                 s.error().message.c_str());
        QCOMPARE(codeOf(store.load(dir.filePath("missing.json")).error()), QString("io"));
        RobotModel invalid = oddModel();
        invalid.homeDeg[1] = 500.0;
        QCOMPARE(codeOf(store.setModel(invalid).error()), QString("config_invalid"));

        QCOMPARE(changed.count(), 1);
        QVERIFY(sameModel(store.model(), oddModel()));
        QCOMPARE(store.sourcePath(), goodPath);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestRobotConfig)
#include "tst_robotconfig.moc"
