// MealLogFile on a real disk: whole lines back, the bound keeps the newest whole meals, a
// child killed by SIGKILL while appending leaves only whole lines, a full disk fails with
// DiskFull naming the file and leaves no torn line, a torn line is skipped when read.

#include "common/filesizelimit.h"
#include "common/testmain.h"
#include "session/mealjson.h"
#include "session/meallogfile.h"

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <csignal>
#include <cstdlib>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

//! Set in the child's environment: the log it appends to until it is killed.
constexpr const char *kChildLogVariable = "SPOONBOT_MEALLOG_CHILD";

BiteRecord bite(qint64 startMs, int bowl)
{
    BiteRecord b;
    b.startMs = startMs;
    b.bowl = bowl;
    b.completed = true;
    b.phaseS = {2.5, 3.0, 4.25, 1.5, 5.0};
    return b;
}

//! The child: appends bites 0, 1, 2, ... of one meal, printing each count once it is on disk.
int runChild(const QString &path)
{
    MealLogFile log(path);
    for (qint64 i = 0;; ++i) {
        if (!log.append(biteLine(1000, bite(i, int(i % 4)))))
            return 2;
        std::printf("%lld\n", static_cast<long long>(i + 1));
        std::fflush(stdout);
    }
}

} // namespace

class TestMealLogFile : public QObject
{
    Q_OBJECT

private slots:
    void appendsWholeLinesAndReadsThemBack()
    {
        QTemporaryDir dir;
        MealLogFile log(dir.filePath(QStringLiteral("sub/Anna.jsonl"))); // the folder is made
        QVERIFY(log.append(biteLine(1000, bite(1000, 0))).ok());
        QVERIFY(log.append(biteLine(1000, bite(61000, 3))).ok());
        QVERIFY(log.append(endLine(1000, 90000)).ok());
        const MealLogContents contents = parseMealLog(log.readAll().value(), QStringLiteral("Anna"));
        QCOMPARE(contents.skippedLines, 0);
        QCOMPARE(contents.meals.size(), std::size_t(1));
        const MealRecord &meal = contents.meals.front();
        QCOMPARE(meal.startMs, 1000);
        QCOMPARE(meal.endMs, std::optional<qint64>(90000));
        QCOMPARE(meal.bites.size(), std::size_t(2));
        QCOMPARE(meal.bites[1].bowl, 3);
        QCOMPARE(meal.bites[1].phaseS[2], 4.25);
        QCOMPARE(meal.bites[1].waitedAtMouthS(), 1.5);
    }

    void sizeIsBoundedAndOnlyWholeMealsAreDropped()
    {
        QTemporaryDir dir;
        constexpr qint64 kMaxBytes = 8 * 1024;
        MealLogFile log(dir.filePath(QStringLiteral("Anna.jsonl")), kMaxBytes);
        constexpr int kBitesPerMeal = 7;
        for (int meal = 0; meal < 30; ++meal) {
            for (int b = 0; b < kBitesPerMeal; ++b)
                QVERIFY(log.append(biteLine(meal * 100000, bite(meal * 100000 + b, b % 4))).ok());
            QVERIFY(log.append(endLine(meal * 100000, meal * 100000 + 99999)).ok());
            QVERIFY(QFile(log.path()).size() <= kMaxBytes);
        }
        const MealLogContents contents = parseMealLog(log.readAll().value(), QStringLiteral("Anna"));
        QCOMPARE(contents.skippedLines, 0);
        QVERIFY(contents.meals.size() >= 3);
        QVERIFY(contents.meals.size() < 30);
        QCOMPARE(contents.meals.back().startMs, 29 * 100000); // the newest is kept
        for (const MealRecord &meal : contents.meals) {
            QCOMPARE(meal.bites.size(), std::size_t(kBitesPerMeal));
            QVERIFY(meal.endMs.has_value());
        }
    }

    // A child appends as fast as it can and is killed with SIGKILL: every line it reported
    // is there, in order, and no line is torn.
    void survivesKillMinus9()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("Anna.jsonl"));
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QString::fromLatin1(kChildLogVariable), path);
        child.setProcessEnvironment(env);
        child.start(QCoreApplication::applicationFilePath(), {});
        QVERIFY(child.waitForStarted());
        qint64 reported = 0;
        QElapsedTimer waited;
        waited.start();
        while (reported < 200 && waited.elapsed() < 60000) {
            child.waitForReadyRead(1000);
            while (child.canReadLine())
                reported = child.readLine().trimmed().toLongLong();
        }
        QVERIFY2(reported >= 200, qPrintable(QString::number(reported)));
        QVERIFY(::kill(static_cast<pid_t>(child.processId()), SIGKILL) == 0);
        QVERIFY(child.waitForFinished());
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        const MealLogContents contents = parseMealLog(MealLogFile(path).readAll().value(), QStringLiteral("Anna"));
        QCOMPARE(contents.skippedLines, 0);
        QCOMPARE(contents.meals.size(), std::size_t(1));
        const std::vector<BiteRecord> &bites = contents.meals.front().bites;
        QVERIFY(qint64(bites.size()) >= reported);
        for (std::size_t i = 0; i < bites.size(); ++i)
            QCOMPARE(bites[i].startMs, qint64(i));
        qInfo("killed after %lld reported appends; %zu lines on disk", static_cast<long long>(reported), bites.size());
    }

    void fullDiskFailsWithDiskFullAndLeavesNoTornLine()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("Anna.jsonl"));
        MealLogFile log(path);
        QVERIFY(log.append(biteLine(1000, bite(1000, 0))).ok());
        const qint64 sizeBytes = QFile(path).size();
        VoidResult full = Done{};
        {
            test::FileSizeLimit limit(static_cast<rlim_t>(sizeBytes + 20)); // room for part of a line
            QVERIFY(limit.active());
            full = log.append(biteLine(1000, bite(2000, 1)));
        }
        QVERIFY(!full.ok());
        QCOMPARE(full.error().code, ErrorCode::DiskFull);
        QVERIFY2(QString::fromStdString(full.error().message).contains(path), full.error().message.c_str());
        QCOMPARE(QFile(path).size(), sizeBytes); // the part written was cut off again
        QVERIFY(log.append(biteLine(1000, bite(3000, 2))).ok()); // room again: it goes on
        const MealLogContents contents = parseMealLog(log.readAll().value(), QStringLiteral("Anna"));
        QCOMPARE(contents.skippedLines, 0);
        QCOMPARE(contents.meals.front().bites.size(), std::size_t(2));
    }

    void tornAndForeignLinesAreSkipped()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("Anna.jsonl"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(biteLine(1000, bite(1000, 0)));
        file.write("{\"type\":\"bite\",\"meal\":1000,\"start\":5}\n"); // no bowl
        file.write("{\"type\":\"dance\",\"meal\":1000}\n");
        file.write(biteLine(1000, bite(2000, 1)).left(40)); // torn by a power cut
        file.close();
        const MealLogContents contents = parseMealLog(MealLogFile(path).readAll().value(), QStringLiteral("Anna"));
        QCOMPARE(contents.skippedLines, 3);
        QCOMPARE(contents.meals.front().bites.size(), std::size_t(1));
    }

    //! Printed, not asserted: what one append with its sync costs the writer thread.
    void appendTimeIsPrinted()
    {
        QTemporaryDir dir;
        MealLogFile log(dir.filePath(QStringLiteral("Anna.jsonl")));
        QElapsedTimer t;
        qint64 worstNs = 0;
        qint64 totalNs = 0;
        constexpr int kAppends = 50;
        for (int i = 0; i < kAppends; ++i) {
            t.start();
            QVERIFY(log.append(biteLine(1000, bite(i, 0))).ok());
            const qint64 ns = t.nsecsElapsed();
            totalNs += ns;
            worstNs = std::max(worstNs, ns);
        }
        qInfo("meal log append + fdatasync: mean %.3f ms, worst %.3f ms", double(totalNs) / kAppends / 1e6, double(worstNs) / 1e6);
    }
};

int main(int argc, char **argv)
{
    if (const char *path = std::getenv(kChildLogVariable))
        return runChild(QString::fromLocal8Bit(path));
    auto rest = spoonbot::test::takeOwnArguments(argc, argv);
    int restCount = static_cast<int>(rest.size());
    QCoreApplication app(restCount, rest.data());
    TestMealLogFile tc;
    return QTest::qExec(&tc, restCount, rest.data());
}

#include "tst_meallogfile.moc"
