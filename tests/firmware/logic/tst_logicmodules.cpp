// The controller's modules on their own: servo mapping, safety steps, settings storage.

#include "common/testmain.h"
#include "fakeplatform.h"
#include "logic/controller.h"
#include "logic/safety.h"
#include "logic/servo.h"
#include "logic/settings.h"

#include <QtTest/QTest>

#include <algorithm>
#include <cmath>
#include <random>

using namespace spoonbot::test;

class TestLogicModules : public QObject
{
    Q_OBJECT

private slots:
    void servoMapping_data()
    {
        QTest::addColumn<int>("usPerDegX100");
        QTest::addColumn<int>("direction");
        QTest::addColumn<int>("angleCdeg");
        QTest::addColumn<int>("halfUs");
        QTest::newRow("zero") << 1000 << 1 << 0 << 3000;
        QTest::newRow("+1 deg at 10 us/deg") << 1000 << 1 << 100 << 3020;
        QTest::newRow("-45 deg") << 1000 << 1 << -4500 << 2100;
        QTest::newRow("reversed +45 deg") << 1000 << -1 << 4500 << 2100;
        QTest::newRow("0.03 deg at 11.11 us/deg rounds up") << 1111 << 1 << 3 << 3001;
        QTest::newRow("-0.03 deg rounds down") << 1111 << 1 << -3 << 2999;
        QTest::newRow("0.01 deg rounds to nothing") << 1111 << 1 << 1 << 3000;
        QTest::newRow("clamped at the max pulse") << 1000 << 1 << 12000 << 5000;
        QTest::newRow("clamped at the min pulse") << 65535 << 1 << -32768 << 1000;
    }

    void servoMapping()
    {
        QFETCH(int, usPerDegX100);
        QFETCH(int, direction);
        QFETCH(int, angleCdeg);
        QFETCH(int, halfUs);
        proto::JointConfig c; // 1500 us at 0, pulses 500..2500 us
        c.usPerDegX100 = uint16_t(usPerDegX100);
        c.direction = int8_t(direction);
        QCOMPARE(int(fw::servo_pulseHalfUs(c, int16_t(angleCdeg))), halfUs);
    }

    void servoMappingStaysInRangeProperty()
    {
        std::mt19937 rng(propertySeed());
        for (int i = 0; i < propertyCases(); ++i) {
            proto::JointConfig c;
            c.minPulseUs = uint16_t(400 + rng() % 1000);
            c.maxPulseUs = uint16_t(c.minPulseUs + 1 + rng() % (2600 - c.minPulseUs));
            c.zeroPulseUs = uint16_t(c.minPulseUs + rng() % (c.maxPulseUs - c.minPulseUs + 1));
            c.usPerDegX100 = uint16_t(1 + rng() % 65535);
            c.direction = rng() % 2 ? 1 : -1;
            const int16_t angle = int16_t(rng());
            const int pulse = fw::servo_pulseHalfUs(c, angle);
            QVERIFY(pulse >= 2 * c.minPulseUs && pulse <= 2 * c.maxPulseUs);
            const double exact = 2.0 * (c.zeroPulseUs + c.direction * c.usPerDegX100 / 100.0 * angle / 100.0);
            const double clampedExact = std::min(std::max(exact, 2.0 * c.minPulseUs), 2.0 * c.maxPulseUs);
            QVERIFY(std::abs(pulse - clampedExact) <= 0.5 + 1e-9);
        }
    }

    void safetyStep_data()
    {
        QTest::addColumn<int>("velocityCdegS");
        QTest::addColumn<int>("current");
        QTest::addColumn<int>("target");
        QTest::addColumn<int>("next");
        QTest::addColumn<bool>("limited");
        QTest::newRow("small step passes") << 6000 << 0 << 100 << 100 << false;
        QTest::newRow("exactly the limit") << 6000 << 0 << 120 << 120 << false;
        QTest::newRow("cut upward") << 6000 << 0 << 121 << 120 << true;
        QTest::newRow("cut downward") << 6000 << 500 << -9000 << 380 << true;
        QTest::newRow("461 deg/s servo: 9.22 deg per tick") << 46100 << 0 << 9000 << 922 << true;
        QTest::newRow("slowest 0.5 deg/s: 0.01 deg per tick") << 50 << 0 << 9000 << 1 << true;
        QTest::newRow("extremes do not overflow") << 60000 << -32000 << 32000 << -30800 << true;
    }

    void safetyStep()
    {
        QFETCH(int, velocityCdegS);
        QFETCH(int, current);
        QFETCH(int, target);
        QFETCH(int, next);
        QFETCH(bool, limited);
        proto::JointConfig c;
        c.maxVelocityCdegS = uint16_t(velocityCdegS);
        bool wasLimited = false;
        QCOMPARE(int(fw::safety_step(c, int16_t(current), int16_t(target), wasLimited)), next);
        QCOMPARE(wasLimited, limited);
    }

    void settingsBlankStorageGivesDefaults()
    {
        FakePlatform platform; // 0xFF everywhere
        fw::settings_t s;
        s.joints[2].maxVelocityCdegS = 123;
        QVERIFY(!fw::settings_load(platform, s));
        QVERIFY(s.joints[2] == proto::JointConfig());
    }

    void settingsRoundTripAndEveryCorruptionGivesDefaults()
    {
        FakePlatform platform;
        fw::settings_t stored;
        fw::settings_defaults(stored);
        for (uint8_t j = 0; j < proto::kJointCount; ++j) {
            stored.joints[j].zeroPulseUs = uint16_t(1400 + 10 * j);
            stored.joints[j].maxVelocityCdegS = uint16_t(3000 + j);
            stored.joints[j].direction = j % 2 ? -1 : 1;
        }
        const uint16_t crc = fw::settings_store(platform, stored);
        QCOMPARE(crc, fw::settings_crc(stored));
        fw::settings_t loaded;
        QVERIFY(fw::settings_load(platform, loaded));
        for (uint8_t j = 0; j < proto::kJointCount; ++j)
            QVERIFY(loaded.joints[j] == stored.joints[j]);
        for (uint16_t i = 0; i < fw::kSettingsBytes; ++i) {
            platform.storage()[i] ^= 0x04;
            QVERIFY2(!fw::settings_load(platform, loaded), qPrintable(QString::number(i)));
            QVERIFY(loaded.joints[0] == proto::JointConfig());
            platform.storage()[i] ^= 0x04;
        }
    }

    void settingsWithValidCrcButInvalidJointGiveDefaults()
    {
        FakePlatform platform;
        fw::settings_t s;
        fw::settings_defaults(s);
        s.joints[4].direction = 0; // a CRC cannot vouch for a value the firmware rejects
        fw::settings_store(platform, s);
        QVERIFY(!fw::settings_load(platform, s));
        QCOMPARE(int(s.joints[4].direction), 1);
    }

    void controllerPersistsACompleteConfiguration()
    {
        FakePlatform platform;
        {
            fw::Controller first(platform);
            first.begin();
            QCOMPARE(first.configuredMask(), uint8_t(0));
        }
        fw::settings_t s;
        fw::settings_defaults(s);
        s.joints[1].zeroPulseUs = 1234;
        fw::settings_store(platform, s);
        platform.replies.clear();
        fw::Controller second(platform);
        second.begin();
        QCOMPARE(second.configuredMask(), uint8_t(0x1F));
        proto::Hello hello;
        QVERIFY(hello.unpack(platform.replies.at(0).body.data(), uint8_t(platform.replies.at(0).body.size())));
        QCOMPARE(hello.configuredMask, uint8_t(0x1F));
        QCOMPARE(hello.settingsCrc, fw::settings_crc(s));
        platform.storage()[10] ^= 0x80; // corrupt: the next power-up is unconfigured
        fw::Controller third(platform);
        third.begin();
        QCOMPARE(third.configuredMask(), uint8_t(0));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestLogicModules)
#include "tst_logicmodules.moc"
