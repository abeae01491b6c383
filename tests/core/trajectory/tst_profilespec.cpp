#include "common/testmain.h"
#include "trajectory/profilespec.h"

#include <QtTest/QTest>

using namespace spoonbot;

class TestProfileSpec : public QObject
{
    Q_OBJECT

private slots:
    void namesParseAndPrintBack_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("order");
        QTest::addColumn<QString>("printed");
        const int poly = static_cast<int>(ProfileKind::Polynomial);
        QTest::newRow("linear") << "linear" << poly << 1 << "linear";
        QTest::newRow("parabolic") << "parabolic" << poly << 2 << "parabolic";
        QTest::newRow("cubic") << "cubic" << poly << 3 << "cubic";
        QTest::newRow("quintic") << "quintic" << poly << 5 << "quintic";
        QTest::newRow("septic") << "septic" << poly << 7 << "septic";
        QTest::newRow("nonic") << "nonic" << poly << 9 << "nonic";
        QTest::newRow("poly:4") << "poly:4" << poly << 4 << "poly:4";
        QTest::newRow("poly:15") << "poly:15" << poly << 15 << "poly:15";
        QTest::newRow("poly:7 prints septic") << "poly:7" << poly << 7 << "septic";
        // People say trapezoidal (the velocity's shape); lspb stays accepted.
        QTest::newRow("trapezoidal") << "trapezoidal" << static_cast<int>(ProfileKind::Lspb) << 0 << "trapezoidal";
        QTest::newRow("lspb") << "lspb" << static_cast<int>(ProfileKind::Lspb) << 0 << "trapezoidal";
        QTest::newRow("cycloidal") << "cycloidal" << static_cast<int>(ProfileKind::Cycloidal) << 0 << "cycloidal";
        QTest::newRow("scurve") << "scurve" << static_cast<int>(ProfileKind::SCurve) << 0 << "scurve";
    }
    void namesParseAndPrintBack()
    {
        QFETCH(QString, name);
        QFETCH(int, kind);
        QFETCH(int, order);
        QFETCH(QString, printed);
        const Result<ProfileSpec> spec = parseProfile(name.toStdString());
        QVERIFY2(spec.ok(), spec.error().message.c_str());
        QCOMPARE(static_cast<int>(spec->kind), kind);
        if (spec->kind == ProfileKind::Polynomial)
            QCOMPARE(spec->order, order);
        QCOMPARE(QString::fromStdString(toString(*spec)), printed);
        QVERIFY(*parseProfile(toString(*spec)) == *spec);
    }

    void badNamesAreRejected_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("mentions");
        QTest::newRow("unknown") << "quartic" << "unknown profile \"quartic\"";
        QTest::newRow("empty") << "" << "unknown profile";
        QTest::newRow("case matters") << "Septic" << "unknown profile";
        QTest::newRow("poly without order") << "poly:" << "unknown profile";
        QTest::newRow("poly with letters") << "poly:5a" << "unknown profile";
        QTest::newRow("poly:0") << "poly:0" << "order in \"poly:0\" is 0; must be 1..15";
        QTest::newRow("poly:16") << "poly:16" << "order in \"poly:16\" is 16; must be 1..15";
    }
    void badNamesAreRejected()
    {
        QFETCH(QString, name);
        QFETCH(QString, mentions);
        const Result<ProfileSpec> spec = parseProfile(name.toStdString());
        QVERIFY(!spec.ok());
        QCOMPARE(spec.error().code, ErrorCode::InvalidArgument);
        QVERIFY2(spec.error().message.find(mentions.toStdString()) != std::string::npos,
                 spec.error().message.c_str());
    }

    void conditionCountsFollowTheOrder_data()
    {
        QTest::addColumn<int>("order");
        QTest::addColumn<int>("start");
        QTest::addColumn<int>("end");
        QTest::addColumn<int>("boundedRates");
        QTest::newRow("linear") << 1 << 1 << 1 << 1;
        QTest::newRow("parabolic") << 2 << 2 << 1 << 1;
        QTest::newRow("cubic") << 3 << 2 << 2 << 2;
        QTest::newRow("quartic") << 4 << 3 << 2 << 2;
        QTest::newRow("quintic") << 5 << 3 << 3 << 3;
        QTest::newRow("septic") << 7 << 4 << 4 << 3;
        QTest::newRow("nonic") << 9 << 5 << 5 << 3;
        QTest::newRow("poly:14") << 14 << 8 << 7 << 3;
    }
    void conditionCountsFollowTheOrder()
    {
        QFETCH(int, order);
        QFETCH(int, start);
        QFETCH(int, end);
        QFETCH(int, boundedRates);
        QCOMPARE(startConditionCount(order), start);
        QCOMPARE(endConditionCount(order), end);
        QCOMPARE(start + end, order + 1);
        QCOMPARE(boundedRateCount(ProfileSpec{ProfileKind::Polynomial, order}), boundedRates);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestProfileSpec)
#include "tst_profilespec.moc"
