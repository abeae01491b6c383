// The files the package installs for the desktop, read as the system will read them: the
// udev rule covers exactly the boards spoonbot recognises, the desktop entry and AppStream
// metadata name each other, the program and the icon; the German catalogue is complete and
// the compiled one translates what the caregiver reads.

#include "common/testmain.h"
#include "ports/portdiscovery.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest/QTest>

namespace {

QString readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return QString::fromUtf8(file.readAll());
}

const QString kRulesPath = QStringLiteral(SPOONBOT_SOURCE_DIR "/packaging/70-spoonbot.rules");
const QString kGermanTsPath = QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/translations/spoonbot_de.ts");
const QString kDesktopPath = QStringLiteral(SPOONBOT_SOURCE_DIR "/packaging/spoonbot.desktop");
const QString kMetainfoPath = QStringLiteral(SPOONBOT_BINARY_DIR "/packaging/" SPOONBOT_APP_ID ".metainfo.xml");

struct UsbMatch
{
    quint16 vendor;
    quint16 product;
};

//! Every vendor:product pair the rule's ATTRS lines match ("0010|0042" alternatives expanded).
QList<UsbMatch> ruleMatches(const QString &rules)
{
    QList<UsbMatch> matches;
    const QRegularExpression line(
        QStringLiteral("^ATTRS\\{idVendor\\}==\"([0-9a-f]{4})\", ATTRS\\{idProduct\\}==\"([0-9a-f|]+)\""),
        QRegularExpression::MultilineOption);
    for (auto it = line.globalMatch(rules); it.hasNext();) {
        const QRegularExpressionMatch match = it.next();
        for (const QString &product : match.captured(2).split(QLatin1Char('|')))
            matches.append({match.captured(1).toUShort(nullptr, 16), product.toUShort(nullptr, 16)});
    }
    return matches;
}

QString desktopValue(const QString &key)
{
    const QRegularExpression line(QStringLiteral("^%1=(.*)$").arg(key), QRegularExpression::MultilineOption);
    return line.match(readFile(kDesktopPath)).captured(1);
}

QString xmlElement(const QString &xml, const QString &pattern)
{
    return QRegularExpression(pattern).match(xml).captured(1);
}

//! %1, %L2, %n ... of a message, sorted: a translation must keep every one.
QStringList placeholders(const QString &text)
{
    QStringList found;
    static const QRegularExpression pattern(QStringLiteral("%L?\\d+|%n"));
    for (auto it = pattern.globalMatch(text); it.hasNext();)
        found << it.next().captured();
    found.sort();
    return found;
}

} // namespace

class TestPackageFiles : public QObject
{
    Q_OBJECT

private slots:
    void udevRuleCoversTheMegaBoards_data()
    {
        QTest::addColumn<int>("vendor");
        QTest::addColumn<int>("product");
        QTest::newRow("Mega 2560 R1") << 0x2341 << 0x0010;
        QTest::newRow("Mega 2560 R3") << 0x2341 << 0x0042;
        QTest::newRow("Mega ADK 0210") << 0x2341 << 0x0210;
        QTest::newRow("Mega 0242") << 0x2341 << 0x0242;
        QTest::newRow("arduino.org 0010") << 0x2A03 << 0x0010;
        QTest::newRow("arduino.org 0042") << 0x2A03 << 0x0042;
        QTest::newRow("CH340 clone") << 0x1A86 << 0x7523;
    }
    void udevRuleCoversTheMegaBoards()
    {
        QFETCH(int, vendor);
        QFETCH(int, product);
        const QList<UsbMatch> matches = ruleMatches(readFile(kRulesPath));
        QVERIFY(std::any_of(matches.cbegin(), matches.cend(),
                            [&](const UsbMatch &m) { return m.vendor == vendor && m.product == product; }));
        QVERIFY(spoonbot::ports::isLikelyArduino(quint16(vendor), quint16(product)));
    }

    void udevRuleMatchesNothingSpoonbotWouldNotOffer()
    {
        const QList<UsbMatch> matches = ruleMatches(readFile(kRulesPath));
        QCOMPARE(matches.size(), 7);
        for (const UsbMatch &m : matches)
            QVERIFY2(spoonbot::ports::isLikelyArduino(m.vendor, m.product),
                     qPrintable(QStringLiteral("%1:%2").arg(m.vendor, 4, 16, QLatin1Char('0')).arg(m.product, 4, 16, QLatin1Char('0'))));
    }

    void udevRuleGrantsTheSeatUserAndNamesTheBoard()
    {
        const QString rules = readFile(kRulesPath);
        const QRegularExpression board(QStringLiteral("^LABEL=\"spoonbot_board\"\\n(.*)$"), QRegularExpression::MultilineOption);
        const QString action = board.match(rules).captured(1);
        for (const char *key : {"TAG+=\"uaccess\"", "MODE=\"0660\"", "GROUP=\"dialout\"", "SYMLINK+=\"spoonbot\"",
                                "SYMLINK+=\"spoonbot-%k\""})
            QVERIFY2(action.contains(QLatin1String(key)), key);
        QVERIFY(rules.contains(QLatin1String("SUBSYSTEM!=\"tty\", GOTO=\"spoonbot_end\"")));
        // logind applies uaccess in 73-seat-late.rules: the rule must sort before it.
        QVERIFY(QFileInfo(kRulesPath).fileName() < QStringLiteral("73"));
    }

    void desktopEntryStartsTheInstalledProgram()
    {
        QCOMPARE(desktopValue(QStringLiteral("Exec")), QStringLiteral("spoonbot"));
        QCOMPARE(desktopValue(QStringLiteral("Icon")), QStringLiteral("spoonbot"));
        QCOMPARE(desktopValue(QStringLiteral("Type")), QStringLiteral("Application"));
        QVERIFY(QFileInfo::exists(QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/icons/spoonbot.svg")));
    }

    void metainfoNamesTheDesktopEntryAndThisVersion()
    {
        const QString xml = readFile(kMetainfoPath);
        const QString id = xmlElement(xml, QStringLiteral("<id>([^<]+)</id>"));
        // The id the GUI gives Wayland (setDesktopFileName) and the desktop file's installed name.
        QCOMPARE(id, QStringLiteral(SPOONBOT_APP_ID));
        QVERIFY2(!id.contains(QLatin1String("invalid")) && !id.contains(QLatin1String("example")), qPrintable(id));
        QCOMPARE(id.count(QLatin1Char('.')), 2);
        QCOMPARE(xmlElement(xml, QStringLiteral("<launchable type=\"desktop-id\">([^<]+)</launchable>")),
                 id + QStringLiteral(".desktop"));
        QCOMPARE(xmlElement(xml, QStringLiteral("<release version=\"([^\"]+)\"")), QStringLiteral(SPOONBOT_VERSION));
        QVERIFY(!xml.contains(QLatin1Char('@'))); // every @VAR@ was configured
    }

    void projectIsLicensedGpl3OrLater()
    {
        QCOMPARE(xmlElement(readFile(kMetainfoPath), QStringLiteral("<project_license>([^<]+)</project_license>")),
                 QStringLiteral("GPL-3.0-or-later"));
        QVERIFY(readFile(QStringLiteral(SPOONBOT_SOURCE_DIR "/LICENSE")).contains(QLatin1String("Version 3, 29 June 2007")));
        const QString copyright = readFile(QStringLiteral(SPOONBOT_SOURCE_DIR "/packaging/debian/copyright"));
        QVERIFY(copyright.startsWith(QLatin1String("Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/")));
        QVERIFY(copyright.contains(QLatin1String("License: GPL-3.0+\n")));
        // The changelog's newest entry is the version being built.
        const QString changelog = readFile(QStringLiteral(SPOONBOT_SOURCE_DIR "/packaging/debian/changelog"));
        QVERIFY2(changelog.startsWith(QStringLiteral("spoonbot (" SPOONBOT_VERSION "-1) ")), qPrintable(changelog.left(40)));
        // ...released on the day the AppStream entry gives.
        const QString trailer = xmlElement(changelog, QStringLiteral("\n -- [^\n]*>  ([^\n]+)"));
        const QDate released = QDateTime::fromString(trailer, Qt::RFC2822Date).date();
        QVERIFY2(released.isValid(), qPrintable(trailer));
        QCOMPARE(released.toString(Qt::ISODate),
                 xmlElement(readFile(kMetainfoPath), QStringLiteral("<release version=\"[^\"]+\" date=\"([^\"]+)\"")));
    }

    void germanCatalogueIsCompleteAndKeepsThePlaceholders()
    {
        QFile file(kGermanTsPath);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        int messages = 0;
        QString source;
        while (!xml.atEnd()) {
            if (xml.readNext() != QXmlStreamReader::StartElement)
                continue;
            if (xml.name() == QLatin1String("source")) {
                source = xml.readElementText();
            } else if (xml.name() == QLatin1String("translation")) {
                ++messages;
                const bool unfinished = xml.attributes().value(QLatin1String("type")) == QLatin1String("unfinished");
                const QString translation = xml.readElementText();
                QVERIFY2(!unfinished && !translation.isEmpty(), qPrintable(QStringLiteral("untranslated: ") + source));
                QVERIFY2(placeholders(translation) == placeholders(source),
                         qPrintable(source + QStringLiteral(" -> ") + translation));
            }
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(messages >= 300);
    }

    void germanCatalogueTranslatesWhatTheCaregiverReads()
    {
        QTranslator german;
        QVERIFY(german.load(QStringLiteral(SPOONBOT_BINARY_DIR "/packaging/spoonbot_de.qm")));
        QCOMPARE(german.translate("spoonbot::CaregiverScreen", "Feed"), QStringLiteral("Essen geben"));
        QCOMPARE(german.translate("spoonbot::StopBar", "STOP"), QStringLiteral("STOPP"));
        QCOMPARE(german.translate("CaregiverPhase", "To bowl"), QStringLiteral("Zur Schale"));
        // Looked up under the class's own context, as tr() does.
        QCOMPARE(german.translate("spoonbot::ModelTable", "Jerk [°/s³]"), QStringLiteral("Ruck [°/s³]"));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestPackageFiles)
#include "tst_packagefiles.moc"
