// The README cannot drift from the program: its spoonbot-cli examples run as written and
// its Table VII table holds what `compare` computes.

#include "clirun.h"
#include "common/samplesjson.h"
#include "common/testmain.h"

#include <QFile>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest/QTest>

namespace {

using spoonbot::test::runCli;
using Run = spoonbot::test::CliRun;

QString readme()
{
    QFile file(QStringLiteral(SPOONBOT_SOURCE_DIR "/README.md"));
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

//! Shell words, double quotes kept together, without the quotes.
QStringList shellWords(const QString &line)
{
    QStringList words;
    static const QRegularExpression word(QStringLiteral("\"([^\"]*)\"|(\\S+)"));
    for (auto it = word.globalMatch(line); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        words << (m.capturedStart(1) >= 0 ? m.captured(1) : m.captured(2));
    }
    return words;
}

struct Example
{
    QStringList arguments; //!< after spoonbot-cli
    int exitCode = 0;      //!< "# … exit 3" in its comment, else 0
};

//! Every spoonbot-cli command in the README's sh blocks, continuation lines joined.
QList<Example> examples()
{
    QList<Example> found;
    bool inShell = false;
    QString pending;
    for (const QString &raw : readme().split(QLatin1Char('\n'))) {
        const QString line = raw.trimmed();
        if (line.startsWith(QLatin1String("```"))) {
            inShell = line == QLatin1String("```sh");
            continue;
        }
        if (!inShell || (pending.isEmpty() && !line.startsWith(QLatin1String("spoonbot-cli "))))
            continue;
        pending += QLatin1Char(' ') + line;
        if (pending.endsWith(QLatin1Char('\\'))) {
            pending.chop(1);
            continue;
        }
        Example example;
        const qsizetype comment = pending.indexOf(QLatin1String(" #"));
        const QString comments = comment < 0 ? QString() : pending.mid(comment);
        if (const auto m = QRegularExpression(QStringLiteral("exit (\\d)")).match(comments); m.hasMatch())
            example.exitCode = m.captured(1).toInt();
        QStringList words = shellWords(comment < 0 ? pending : pending.left(comment));
        words.removeFirst(); // spoonbot-cli
        const qsizetype redirect = words.indexOf(QStringLiteral(">"));
        if (redirect >= 0)
            words = words.mid(0, redirect);
        example.arguments = words;
        found << example;
        pending.clear();
    }
    return found;
}

} // namespace

class TestReadme : public QObject
{
    Q_OBJECT

private slots:
    void examplesRunAsWritten_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<int>("exitCode");
        int count = 0;
        for (const Example &example : examples()) {
            const QString command = example.arguments.value(0);
            // flash needs a board; run is tested on the simulated robot by tst_cli.
            if (command == QLatin1String("flash") || command == QLatin1String("run"))
                continue;
            QTest::newRow(qPrintable(example.arguments.join(QLatin1Char(' ')).left(60))) << example.arguments
                                                                                         << example.exitCode;
            ++count;
        }
        QVERIFY2(count >= 10, qPrintable(QString::number(count)));
    }
    void examplesRunAsWritten()
    {
        QFETCH(QStringList, arguments);
        QFETCH(int, exitCode);
        QTemporaryDir dir;
        for (QString &argument : arguments) {
            if (argument.startsWith(QLatin1String("resources/")))
                argument.prepend(QStringLiteral(SPOONBOT_SOURCE_DIR "/"));
            else if (argument.endsWith(QLatin1String(".png")) || argument.endsWith(QLatin1String(".svg")))
                argument = dir.filePath(argument); // pictures go to a scratch directory
        }
        const Run run = runCli(arguments);
        QVERIFY2(run.exitCode == exitCode, qPrintable(QStringLiteral("exit %1: %2").arg(run.exitCode).arg(run.err)));
        if (arguments.contains(QStringLiteral("json")))
            QVERIFY(run.json().value(QStringLiteral("schema")).toString().startsWith(QLatin1String("spoonbot.")));
    }

    void tableSevenHoldsWhatCompareComputes()
    {
        const QString text = readme();
        const qsizetype begin = text.indexOf(QLatin1String("<!-- table7 -->"));
        const qsizetype end = text.indexOf(QLatin1String("<!-- /table7 -->"));
        QVERIFY(begin >= 0 && end > begin);
        const Run run = runCli({"compare", "--profiles", "parabolic,cubic,quintic,septic,nonic", "--from", "90,90,0,0,-101",
                                "--to", "90,90,0,0,0.5", "--duration", "6", "--joints", "5", "--format", "json"});
        QCOMPARE(run.exitCode, 0);
        const auto shown = [](const QJsonValue &value) {
            return value.isNull() ? QStringLiteral("unbounded") : QString::number(value.toDouble(), 'f', 3);
        };
        int rows = 0;
        for (const QString &line : text.mid(begin, end - begin).split(QLatin1Char('\n'))) {
            QStringList cells = line.split(QLatin1Char('|'));
            if (cells.size() < 11 || line.contains(QLatin1String("---")) || line.contains(QLatin1String("profile")))
                continue;
            for (QString &cell : cells)
                cell = cell.trimmed();
            const QJsonObject m = spoonbot::test::jointMetrics(run.json(), 5, rows);
            QCOMPARE(cells[1], spoonbot::test::curveOf(run.json(), rows)["label"].toString());
            const QStringList computed{shown(m["middle"]["v_deg_s"]), shown(m["end"]["v_deg_s"]),
                                       shown(m["peak_velocity_deg_s"]), shown(m["start"]["a_deg_s2"]),
                                       shown(m["middle"]["a_deg_s2"]), shown(m["end"]["a_deg_s2"]),
                                       shown(m["peak_acceleration_deg_s2"]), shown(m["peak_jerk_deg_s3"])};
            QCOMPARE(cells.mid(2, 8), computed);
            ++rows;
        }
        QCOMPARE(rows, 5);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestReadme)
#include "tst_readme.moc"
