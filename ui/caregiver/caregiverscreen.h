#pragma once
// The caregiver's screen (the default): a very large Feed, bowls 1-4 as large buttons,
// progress by phase, Pause/Continue, Done at the mouth, speed and dwell in plain words, and
// keyboard / one-switch / two-switch control. Feed is disabled with the reason in words.
// Space / Enter (and the switches) always mean the visible primary action — Feed, Done,
// Continue or Take the spoon back — whatever widget has the focus, and the focus moves to it
// at every change. After a stop on the way, Take the spoon back and Go home replace Feed.
// Rest parks the arm away from the face; one big Continue meal then replaces Feed. At the
// mouth a timed wait counts down and +5 s gives extra time without leaving the screen.
// The Meal panel stands at the right.

#include "caregiver/mealpanel.h"
#include "caregiver/switchinput.h"
#include "session/feedingsession.h"

#include <QWidget>

#include <array>

class QButtonGroup;
class QComboBox;
class QGridLayout;
class QGroupBox;
class QHBoxLayout;
class QVBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;

namespace spoonbot {

class CaregiverScreen : public QWidget
{
    Q_OBJECT

public:
    CaregiverScreen(session::FeedingSession &session, session::MealTracker &meals, QWidget *parent = nullptr);

    //! Chooses 0-based `bowl`; its button shows checked.
    void selectBowl(int bowl);

    QPushButton *feedButton() const { return m_feed; }
    QPushButton *doneButton() const { return m_done; }
    QPushButton *pauseButton() const { return m_pause; }
    QPushButton *restButton() const { return m_rest; }
    QPushButton *continueMealButton() const { return m_continue; }
    QPushButton *extraTimeButton() const { return m_extraTime; }
    //! What Space, Enter and the switches press now: Feed, Done (+5 s in a wait without
    //! Done), Continue, Continue meal or Take the spoon back; none while the arm moves or nothing can be done.
    QPushButton *primaryAction() const;
    QPushButton *bowlButton(int bowl) const { return m_bowls[static_cast<std::size_t>(bowl)]; }
    QLabel *reasonLabel() const { return m_reason; }
    QProgressBar *progressBar() const { return m_progress; }
    //! The label of caregiver step `index` (0 = to bowl … 4 = returning); its accessible
    //! description says "now", "done" or "to come".
    QLabel *stepLabel(int index) const { return m_steps[static_cast<std::size_t>(index)]; }
    SwitchInput &switchInput() { return m_switch; }
    MealPanel *mealPanel() const { return m_meal; }
    //! The compact layout for short screens: smaller buttons and fonts, Pause beside Feed,
    //! the options in one row.
    void setCompact(bool compact);
    bool isCompact() const { return m_compact; }

signals:
    //! The caregiver changed the speed or the dwell of the current profile.
    void profileEdited(const spoonbot::session::UserProfile &profile);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    QWidget *buildOptions();
    void buildWayBack(QHBoxLayout *row);
    //! Sizes and fonts of the large (false) or compact (true) layout.
    void applySizes();
    void feed();
    //! Shows `failedText` (with %1 = the reason in plain words, the exact one in the tooltip)
    //! if `status` failed, else clears it.
    void showOutcome(const VoidResult &status, const QString &failedText);
    void activate();
    void focusPrimary();
    void step(int delta);
    void togglePause();
    void editProfile();
    void refresh();
    void showPhase(session::CaregiverPhase phase);
    //! What the reason line says at the mouth: how long the wait still lasts, if timed.
    QString atMouthText() const;

    session::FeedingSession &m_session;
    SwitchInput m_switch;
    int m_bowl = 0;
    std::array<QPushButton *, session::kBowlCount> m_bowls{};
    QButtonGroup *m_bowlGroup = nullptr;
    QPushButton *m_feed = nullptr;
    QPushButton *m_continue = nullptr; //!< Continue meal, in Feed's place while resting
    QPushButton *m_rest = nullptr;
    QPushButton *m_extraTime = nullptr; //!< +5 s during a timed wait at the mouth
    QPushButton *m_done = nullptr;
    QPushButton *m_pause = nullptr;
    QPushButton *m_takeBack = nullptr;
    QPushButton *m_goHome = nullptr;
    QLabel *m_reason = nullptr;
    std::array<QLabel *, 5> m_steps{};
    QProgressBar *m_progress = nullptr;
    QComboBox *m_speed = nullptr;
    QComboBox *m_dwell = nullptr;
    QComboBox *m_controls = nullptr;
    QString m_lastError; //!< why the last action failed, in plain words; empty = it did not
    bool m_compact = false;
    QHBoxLayout *m_feedRow = nullptr;
    QVBoxLayout *m_layout = nullptr;
    MealPanel *m_meal = nullptr;
    QGroupBox *m_options = nullptr;
    QGridLayout *m_optionsGrid = nullptr;
    std::array<QLabel *, 3> m_optionLabels{};
};

} // namespace spoonbot
