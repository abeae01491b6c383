#pragma once
// What the main-window suites share: the example profile, the caregiver step shown now, a
// widget by accessible name, and a press at a place on the screen delivered the way a window
// system delivers it.

#include "caregiver/caregiverscreen.h"
#include "common/types.h"
#include "guibench.h"

#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QTemporaryDir>
#include <QTest>
#include <QWindow>

namespace spoonbot::test {

inline const QString kExamplePoses = QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json");
//! Emulated time a whole cycle of the example profile needs at most [ms].
inline constexpr int kCycleBudgetMs = 60000;
inline constexpr int kStepCount = 5;

inline double maxDistanceDeg(const JointVector &a, const JointVector &b) { return (a - b).cwiseAbs().maxCoeff(); }

//! 1-based caregiver step shown as "now", 0 if none, 6 if every step shows "done".
inline int shownStep(const CaregiverScreen &screen)
{
    int done = 0;
    for (int i = 0; i < kStepCount; ++i) {
        const QString where = screen.stepLabel(i)->accessibleDescription();
        if (where == QStringLiteral("now"))
            return i + 1;
        done += where == QStringLiteral("done") ? 1 : 0;
    }
    return done == kStepCount ? kStepCount + 1 : 0;
}

//! Puts the example poses file into `directory` as the profile "Example".
inline bool installExample(const QString &directory)
{
    return QFile::copy(kExamplePoses, directory + QStringLiteral("/Example.json"));
}

//! A temporary profile directory holding the example profile (a base, so it is made first).
struct ExampleProfileDirectory
{
    ExampleProfileDirectory() { installed = installExample(directory.path()); }
    QTemporaryDir directory;
    bool installed = false;
};

//! The GUI bench on the example profile; check `installed`, then showWindow().
class ExampleBench : private ExampleProfileDirectory, public GuiBench
{
public:
    ExampleBench()
        : GuiBench(directory.path())
    {
    }
    using ExampleProfileDirectory::installed;
    QString profileDirectory() const { return directory.path(); }
};

//! The first widget of type Widget below `root` with that accessible name, or nullptr.
template <typename Widget>
Widget *findNamed(QWidget *root, const QString &accessibleName)
{
    for (Widget *w : root->findChildren<Widget *>()) {
        if (w->accessibleName() == accessibleName)
            return w;
    }
    return nullptr;
}

//! The window a window system gives a press at `globalPos` [px]: an open popup (it grabs the
//! pointer), else the topmost window there: tool tips above modal dialogs above the rest.
inline QWindow *windowTakingPressAt(const QPoint &globalPos)
{
    if (const QWidget *popup = QApplication::activePopupWidget())
        return popup->windowHandle();
    QWindow *top = nullptr;
    int topRank = -1;
    for (QWindow *w : QGuiApplication::topLevelWindows()) {
        if (!w->isVisible() || !w->geometry().contains(globalPos))
            continue;
        const int rank = w->type() == Qt::ToolTip ? 2 : (w->modality() != Qt::NonModal ? 1 : 0);
        if (rank > topRank) {
            top = w;
            topRank = rank;
        }
    }
    return top;
}

//! A real left click at `globalPos` [px], through the window system's path (modality and
//! popups apply, unlike QTest::mouseClick on a widget).
inline void clickOnScreen(const QPoint &globalPos)
{
    QWindow *window = windowTakingPressAt(globalPos);
    QVERIFY(window);
    const QPoint local = window->mapFromGlobal(globalPos);
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, local);
    // The press may have closed a popup: the release goes where the pointer is now.
    QWindow *releasedOn = windowTakingPressAt(globalPos);
    QVERIFY(releasedOn);
    QTest::mouseRelease(releasedOn, Qt::LeftButton, Qt::NoModifier, releasedOn->mapFromGlobal(globalPos));
}

//! A one-finger tap at `globalPos` [px] on `device`, through the window system's path.
inline void tapOnScreen(QPointingDevice *device, const QPoint &globalPos)
{
    QWindow *window = windowTakingPressAt(globalPos);
    QVERIFY(window);
    const QPoint local = window->mapFromGlobal(globalPos);
    QTest::touchEvent(window, device).press(0, local, window);
    QTest::touchEvent(window, device).release(0, local, window);
}

inline QPoint globalCenter(const QWidget *widget) { return widget->mapToGlobal(widget->rect().center()); }

} // namespace spoonbot::test
