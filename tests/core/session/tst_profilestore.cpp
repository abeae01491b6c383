// ProfileStore: round trips through the poses-file format, untaught poses, names, the
// create/rename/duplicate/delete life cycle, and corrupt files reported and kept.

#include "common/testmain.h"
#include "cycle/posesfile.h"
#include "sessionposes.h"
#include "session/profilejson.h"
#include "session/profilestore.h"

#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

} // namespace

class TestProfileStore : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void defaultDirectoryIsUnderAppData()
    {
        ProfileStore store;
        QVERIFY(store.directory().startsWith(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)));
        QVERIFY(store.directory().endsWith(QStringLiteral("/profiles")));
    }

    void saveLoadRoundTrip()
    {
        QTemporaryDir dir;
        ProfileStore store(dir.path());
        QSignalSpy changed(&store, &ProfileStore::profilesChanged);
        UserProfile p = test::taughtProfile();
        p.bowls[1].dipDepthMm = 12.5;
        p.bowls[1].scoopLengthMm = 7.0;
        p.parameters.preset = SpeedPreset::Fast;
        p.parameters.dwellS = 3.0;
        QVERIFY(store.save(p).ok());
        QCOMPARE(changed.count(), 1);

        Result<UserProfile> back = store.load(QStringLiteral("Anna"));
        QVERIFY2(back.ok(), back.error().message.c_str());
        QCOMPARE(back->name, QStringLiteral("Anna"));
        QVERIFY(back->homeDeg->isApprox(*p.homeDeg));
        QVERIFY(back->mouthDeg->isApprox(*p.mouthDeg));
        QVERIFY(back->bowls[0].above.jointsDeg->isApprox(*p.bowls[0].above.jointsDeg));
        QCOMPARE(back->bowls[1].dipDepthMm, 12.5);
        QCOMPARE(back->bowls[1].scoopLengthMm, 7.0);
        QVERIFY(!back->bowlTaught(2));
        QVERIFY(!back->bowlTaught(3));
        QCOMPARE(back->parameters.preset, SpeedPreset::Fast);
        QCOMPARE(back->parameters.dwellS, 3.0);
    }

    void fileIsAPosesFileTheCliCanRun()
    {
        QTemporaryDir dir;
        ProfileStore store(dir.path());
        QVERIFY(store.save(test::taughtProfile()).ok());
        Result<PosesFile> file = loadPosesFile(store.pathOf(QStringLiteral("Anna")));
        QVERIFY2(file.ok(), file.error().message.c_str());
        QCOMPARE(file->poses.bowls.size(), std::size_t(kBowlCount));
        QCOMPARE((*file->poses.mouth.jointsDeg)[1], 30.0);
    }

    void restPoseRoundTripsAndAWrongOneIsNamed()
    {
        UserProfile p = test::taughtProfile();
        QVERIFY(!parseUserProfile(userProfileToJson(p), QString())->restDeg); // untaught: rest at home
        p.restDeg = (JointVector() << 150.0, 100.0, -10.0, 0.0, -90.0).finished();
        Result<UserProfile> back = parseUserProfile(userProfileToJson(p), QString());
        QVERIFY(back.ok());
        QCOMPARE(*back->restDeg, *p.restDeg);
        QByteArray json = userProfileToJson(p);
        json.replace("\"rest_deg\": [", "\"rest_deg\": [1, ");
        const Result<UserProfile> wrong = parseUserProfile(json, QString());
        QVERIFY(!wrong.ok());
        QCOMPARE(wrong.error().code, ErrorCode::ConfigInvalid);
        QCOMPARE(wrong.error().message, std::string("profile.rest_deg must hold 5 joint angles [deg]; it holds 6"));
    }

    void untaughtPosesStayUntaught()
    {
        UserProfile p;
        p.name = QStringLiteral("New");
        p.bowls[2].above.jointsDeg = (JointVector() << 1, 2, 3, 4, 5).finished();
        Result<UserProfile> back = parseUserProfile(userProfileToJson(p), QString());
        QVERIFY(back.ok());
        QVERIFY(!back->homeDeg);
        QVERIFY(!back->mouthDeg);
        QVERIFY(!back->bowlTaught(0));
        QVERIFY(back->bowlTaught(2));
        QCOMPARE((*back->bowls[2].above.jointsDeg)[4], 5.0);
        QVERIFY(!back->canFeed());
    }

    void plainPosesFileReadsAsTaught()
    {
        PosesFile file;
        file.poses.home.jointsDeg = JointVector::Constant(10.0);
        file.poses.mouth.jointsDeg = JointVector::Constant(20.0);
        file.poses.bowls.push_back(BowlPose{TaughtPose{JointVector::Constant(30.0), {}}, 5.0, 6.0});
        Result<UserProfile> p = parseUserProfile(posesFileToJson(file), QStringLiteral("imported"));
        QVERIFY2(p.ok(), p.error().message.c_str());
        QCOMPARE(p->name, QStringLiteral("imported"));
        QVERIFY(p->canFeed());
        QCOMPARE((*p->bowls[0].above.jointsDeg)[0], 30.0);
        QVERIFY(!p->bowlTaught(1));
    }

    void namesAreSortedAndAnyTextIsSafe()
    {
        QTemporaryDir dir;
        ProfileStore store(dir.path());
        for (const QString &name : {QStringLiteral("zoe"), QStringLiteral("Ana / room 3"), QStringLiteral("Émile")})
            QVERIFY(store.create(name).ok());
        QCOMPARE(store.names(), (QStringList{QStringLiteral("Ana / room 3"), QStringLiteral("zoe"), QStringLiteral("Émile")}));
        QVERIFY(store.pathOf(QStringLiteral("Ana / room 3")).startsWith(dir.path() + QStringLiteral("/Ana ")));
        QVERIFY(store.load(QStringLiteral("Ana / room 3")).ok());
    }

    void lifeCycle()
    {
        QTemporaryDir dir;
        ProfileStore store(dir.path());
        QVERIFY(store.save(test::taughtProfile(QStringLiteral("A"))).ok());
        QCOMPARE(store.create(QStringLiteral("A")).error().code, ErrorCode::InvalidArgument);
        QCOMPARE(store.create(QStringLiteral("  ")).error().code, ErrorCode::InvalidArgument);

        Result<UserProfile> copy = store.duplicate(QStringLiteral("A"), QStringLiteral("B"));
        QVERIFY(copy.ok());
        QCOMPARE(copy->name, QStringLiteral("B"));
        QVERIFY(store.load(QStringLiteral("B"))->canFeed());

        QCOMPARE(store.rename(QStringLiteral("A"), QStringLiteral("B")).error().code, ErrorCode::InvalidArgument);
        QVERIFY(store.rename(QStringLiteral("A"), QStringLiteral("C")).ok());
        QCOMPARE(store.names(), (QStringList{QStringLiteral("B"), QStringLiteral("C")}));
        QCOMPARE(store.load(QStringLiteral("C"))->name, QStringLiteral("C"));

        QVERIFY(store.remove(QStringLiteral("B")).ok());
        QCOMPARE(store.names(), QStringList{QStringLiteral("C")});
        QCOMPARE(store.remove(QStringLiteral("B")).error().code, ErrorCode::Io);
    }

    void corruptFileIsReportedAndKept_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("mentions");
        QTest::newRow("garbage") << QByteArray("\x01\x02 not json") << QStringLiteral("not JSON");
        QTest::newRow("truncated") << userProfileToJson(test::taughtProfile()).left(120) << QStringLiteral("not JSON");
        QTest::newRow("future schema") << QByteArray(R"({"schema_version": 7})") << QStringLiteral("schema_version");
        QTest::newRow("no home")
            << QByteArray(R"({"schema_version": 1, "bowls": [], "mouth": {"joints_deg": [0,0,0,0,0]}})")
            << QStringLiteral("home");
        QTest::newRow("tip pose") << posesWithTipHome() << QStringLiteral("home has no joints_deg");
    }

    void corruptFileIsReportedAndKept()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, mentions);
        QTemporaryDir dir;
        ProfileStore store(dir.path());
        const QString path = store.pathOf(QStringLiteral("Anna"));
        writeAll(path, bytes);

        QCOMPARE(store.names(), QStringList{QStringLiteral("Anna")});
        Result<UserProfile> loaded = store.load(QStringLiteral("Anna"));
        QVERIFY(!loaded.ok());
        const QString message = QString::fromStdString(loaded.error().message);
        QVERIFY2(message.startsWith(path), qPrintable(message));
        QVERIFY2(message.contains(mentions), qPrintable(message));

        VoidResult saved = store.save(test::taughtProfile());
        QVERIFY(!saved.ok());
        QCOMPARE(saved.error().code, ErrorCode::Io);
        QVERIFY(QString::fromStdString(saved.error().message).contains(QStringLiteral("was kept")));
        QCOMPARE(readAll(path), bytes);
    }

private:
    static QByteArray posesWithTipHome()
    {
        PosesFile file;
        file.poses.home.tip = SpoonTarget{Eigen::Vector3d(100.0, 0.0, 50.0), 0.0};
        file.poses.mouth.jointsDeg = JointVector::Zero();
        file.poses.bowls.push_back(BowlPose{TaughtPose{JointVector::Zero(), {}}, 5.0, 6.0});
        return posesFileToJson(file);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestProfileStore)
#include "tst_profilestore.moc"
