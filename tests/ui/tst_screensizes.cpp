// Every screen of the real main window at 800 x 480, 1024 x 600 and 1920 x 1080, fitted as
// main() fits it: the window is no larger than the screen, and by geometry STOP, Feed, Done,
// the bowl buttons and every label, button and field are fully visible (within their scroll
// area, if the screen scrolls), show their whole text, overlap nothing, and what a caregiver
// touches is at least 44 px high. SPOONBOT_SCREENSHOT_DIR=DIR also saves each grab there.

#include "caregiver/caregiverscreen.h"
#include "common/testmain.h"
#include "feedhelpers.h"
#include "guibench.h"
#include "stopbar.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QStandardPaths>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>

using namespace spoonbot;

namespace {

//! The least height of what a caregiver touches [px] (WCAG 2.5.5 asks 44 CSS px).
constexpr int kTouchHeightPx = 44;
constexpr int kCycleBudgetMs = 60000;
//! The least width of an option combo [px]: a dozen characters of its choice.
constexpr int kComboWidthPx = 120;

//! The scroll area viewport `w` scrolls in, or null when it does not scroll.
const QWidget *scrollViewport(const QWidget *w)
{
    for (const QWidget *p = w->parentWidget(); p; p = p->parentWidget()) {
        if (const auto *area = qobject_cast<const QAbstractScrollArea *>(p->parentWidget()); area && area->viewport() == p)
            return p;
    }
    return nullptr;
}

//! A widget the user reads or touches, drawn by itself (not a part of a view, chart,
//! field or the tab bar, which draw their own children).
bool isLeaf(const QWidget *w)
{
    for (const QWidget *p = w->parentWidget(); p; p = p->parentWidget()) {
        if (qobject_cast<const QAbstractItemView *>(p) || qobject_cast<const QChartView *>(p)
            || qobject_cast<const QComboBox *>(p) || qobject_cast<const QAbstractSpinBox *>(p)
            || qobject_cast<const QTabBar *>(p))
            return false;
    }
    if (const auto *label = qobject_cast<const QLabel *>(w))
        return !label->text().isEmpty() || label->pixmap().isNull() == false;
    return qobject_cast<const QAbstractButton *>(w) || qobject_cast<const QComboBox *>(w)
           || qobject_cast<const QAbstractSpinBox *>(w) || qobject_cast<const QProgressBar *>(w)
           || qobject_cast<const QSlider *>(w);
}

QRect inWindow(const QWidget *w, const QWidget *window) { return QRect(w->mapTo(window, QPoint(0, 0)), w->size()); }

QString describe(const QWidget *w)
{
    QString text;
    if (const auto *label = qobject_cast<const QLabel *>(w))
        text = label->text();
    else if (const auto *button = qobject_cast<const QAbstractButton *>(w))
        text = button->text();
    else
        text = w->accessibleName();
    return QStringLiteral("%1 \"%2\"").arg(QString::fromLatin1(w->metaObject()->className()), text.left(40));
}

//! What is wrong with the visible leaves under `roots` in `window`, one line each.
QStringList layoutProblems(const QWidget *window, const QList<const QWidget *> &roots, const QList<const QWidget *> &touched)
{
    QStringList problems;
    QList<const QWidget *> leaves;
    for (const QWidget *root : roots) {
        for (const QWidget *w : root->findChildren<QWidget *>()) {
            if (w->isVisible() && isLeaf(w))
                leaves.append(w);
        }
    }
    for (const QWidget *w : leaves) {
        const QRect r = inWindow(w, window);
        const QWidget *viewport = scrollViewport(w);
        bool clipped = false;
        for (const QWidget *p = w->parentWidget(); p && p != viewport; p = p->parentWidget())
            clipped = clipped || !inWindow(p, window).contains(r);
        if (clipped || (!viewport && !window->rect().contains(r)))
            problems << QStringLiteral("%1 at %2,%3 %4x%5 is cut off").arg(describe(w)).arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
        const auto *label = qobject_cast<const QLabel *>(w);
        const bool wraps = label && label->wordWrap();
        // A combo may cut a long choice short (its list shows it whole), never to a sliver.
        const QSize needed = wraps ? QSize(0, label->heightForWidth(label->width()))
                             : qobject_cast<const QComboBox *>(w) ? QSize(std::min(kComboWidthPx, w->minimumSizeHint().width()), w->minimumSizeHint().height())
                                                                  : w->minimumSizeHint();
        if (needed.width() > w->width() || needed.height() > w->height())
            problems << QStringLiteral("%1 is %2x%3 but needs %4x%5").arg(describe(w)).arg(w->width()).arg(w->height())
                            .arg(needed.width()).arg(needed.height());
    }
    for (int i = 0; i < leaves.size(); ++i) {
        for (int k = i + 1; k < leaves.size(); ++k) {
            const QWidget *a = leaves[i], *b = leaves[k];
            if (scrollViewport(a) != scrollViewport(b) || a->isAncestorOf(b) || b->isAncestorOf(a))
                continue;
            if (inWindow(a, window).intersects(inWindow(b, window)))
                problems << QStringLiteral("%1 overlaps %2").arg(describe(a), describe(b));
        }
    }
    for (const QWidget *root : touched) {
        for (const QWidget *w : root->findChildren<QWidget *>()) {
            const bool touchable = qobject_cast<const QAbstractButton *>(w) || qobject_cast<const QComboBox *>(w);
            if (touchable && w->isVisible() && isLeaf(w) && w->height() < kTouchHeightPx)
                problems << QStringLiteral("%1 is %2 px high").arg(describe(w)).arg(w->height());
        }
    }
    return problems;
}

} // namespace

class TestScreenSizes : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void everyScreenFits_data()
    {
        QTest::addColumn<QSize>("screen");
        QTest::newRow("800x480") << QSize(800, 480);
        QTest::newRow("1024x600") << QSize(1024, 600);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }

    void everyScreenFits()
    {
        QFETCH(QSize, screen);
        QTemporaryDir dir;
        QVERIFY(test::installExample(dir.path()));
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        MainWindow *window = bench.window.get();
        window->fitTo(QRect(QPoint(0, 0), screen));
        QVERIFY(bench.connect());
        QCOMPARE(window->size(), screen); // no screen's minimum size pushed the window larger

        // At the mouth with "wait until I press Done": Feed and Done are both shown.
        CaregiverScreen *feed = window->caregiver();
        session::UserProfile waitsForDone = *bench.context.session().profile();
        waitsForDone.parameters.dwellS = 0.0;
        bench.context.session().setProfile(waitsForDone);
        QTest::mouseClick(feed->feedButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return bench.context.session().state() == session::SessionState::WaitingForDone; },
                               kCycleBudgetMs));

        QTabWidget *tabs = window->tabs();
        for (int i = 0; i < tabs->count(); ++i) {
            const QStringList problems = screenProblems(*window, screen, i, true);
            QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("\n  "))));
        }
        // Stopped: Clear stop and the longest state line share the bar with STOP.
        QTest::mouseClick(window->stopBar()->stopButton(), Qt::LeftButton);
        QVERIFY(window->stopBar()->clearButton()->isVisible());
        const QStringList problems = screenProblems(*window, screen, 0, false);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("\n  "))));
    }

private:
    //! Shows screen `index` and lists what is wrong with it on `screen` (empty: nothing),
    //! at the mouth (Done shown) or stopped; saves its grab as <size>-<index>-<when>.png when SPOONBOT_SCREENSHOT_DIR is set.
    static QStringList screenProblems(MainWindow &window, QSize screen, int index, bool atMouth)
    {
        QTabWidget *tabs = window.tabs();
        tabs->setCurrentIndex(index);
        QCoreApplication::processEvents();
        const QString when = atMouth ? QStringLiteral("at-mouth") : QStringLiteral("stopped");
        const QString where = QStringLiteral("%1 (%2) at %3x%4:").arg(tabs->tabText(index), when)
                                  .arg(window.width()).arg(window.height());
        if (const QString shots = qEnvironmentVariable("SPOONBOT_SCREENSHOT_DIR"); !shots.isEmpty()) {
            QDir().mkpath(shots);
            window.grab().save(QStringLiteral("%1/%2x%3-%4-%5.png").arg(shots).arg(window.width()).arg(window.height())
                                   .arg(index + 1).arg(when));
        }
        CaregiverScreen *feed = window.caregiver();
        QList<const QWidget *> touched{window.stopBar()};
        QStringList problems;
        if (window.size() != screen)
            problems << QStringLiteral("the window grew to %1x%2").arg(window.width()).arg(window.height());
        if (index == 0) {
            touched << feed;
            QList<const QWidget *> shown{window.stopBar()->stopButton(), feed->feedButton(), feed->bowlButton(0),
                                         feed->bowlButton(3)};
            if (atMouth)
                shown << feed->doneButton();
            for (const QWidget *w : shown) {
                if (!w->isVisible())
                    problems << QStringLiteral("%1 is not shown").arg(describe(w));
            }
        }
        problems << layoutProblems(&window, {window.stopBar(), tabs->currentWidget()}, touched);
        if (problems.isEmpty())
            return {};
        return QStringList{where} << problems;
    }
};

SPOONBOT_TEST_MAIN_GUI(TestScreenSizes)
#include "tst_screensizes.moc"
