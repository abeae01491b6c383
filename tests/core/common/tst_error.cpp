#include "common/error.h"
#include "common/testmain.h"

#include <QtTest/QTest>

using namespace spoonbot;

class TestError : public QObject
{
    Q_OBJECT

private slots:
    void codeNames_data()
    {
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("name");
        QTest::newRow("ok") << int(ErrorCode::Ok) << "ok";
        QTest::newRow("invalid") << int(ErrorCode::InvalidArgument) << "invalid_argument";
        QTest::newRow("limit") << int(ErrorCode::JointLimit) << "joint_limit";
        QTest::newRow("reach") << int(ErrorCode::OutOfReach) << "out_of_reach";
        QTest::newRow("singular") << int(ErrorCode::Singular) << "singular";
        QTest::newRow("infeasible") << int(ErrorCode::Infeasible) << "infeasible";
        QTest::newRow("config") << int(ErrorCode::ConfigInvalid) << "config_invalid";
        QTest::newRow("io") << int(ErrorCode::Io) << "io";
        QTest::newRow("disk_full") << int(ErrorCode::DiskFull) << "disk_full";
    }

    void codeNames()
    {
        QFETCH(int, code);
        QFETCH(QString, name);
        QCOMPARE(QString::fromLatin1(errorCodeName(static_cast<ErrorCode>(code))), name);
    }

    void errorToStringPrefixesTheCode()
    {
        const Error error{ErrorCode::JointLimit, "velocity of joint 3 is 520 deg/s; limit is 461.5 deg/s", 2};
        QCOMPARE(QString::fromStdString(error.toString()),
                 QStringLiteral("joint_limit: velocity of joint 3 is 520 deg/s; limit is 461.5 deg/s"));
    }

    void resultHoldsValueOrError()
    {
        const Result<int> good(42);
        QVERIFY(good.ok());
        QCOMPARE(*good, 42);

        const Result<int> bad(Error{ErrorCode::InvalidArgument, "duration is -1 s; must be > 0"});
        QVERIFY(!bad.ok());
        QCOMPARE(bad.error().code, ErrorCode::InvalidArgument);
        QCOMPARE(bad.error().joint, -1);
    }

    void statusCarriesDone()
    {
        const VoidResult done = Done{};
        QVERIFY(done.ok());
        const VoidResult failed = Error{ErrorCode::Io, "cannot write /x"};
        QVERIFY(!failed);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestError)
#include "tst_error.moc"
