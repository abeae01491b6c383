#pragma once
// The Meal panel of the Feed screen: the meal in progress (bites, minutes, bites per bowl,
// stops), End meal, the profile's past meals, and their export as CSV. It shows what the
// meal log (session::MealTracker) records; it never moves the arm.

#include "common/error.h"
#include "session/mealtracker.h"

#include <QGroupBox>
#include <QTimer>

class QLabel;
class QListWidget;
class QPushButton;

namespace spoonbot {

class MealPanel : public QGroupBox
{
    Q_OBJECT

public:
    explicit MealPanel(session::MealTracker &tracker, QWidget *parent = nullptr);

    //! "Bites: 12 · 18 min", the bowls and the stops of the meal in progress.
    QLabel *summaryLabel() const { return m_summary; }
    QPushButton *endMealButton() const { return m_endMeal; }
    QPushButton *exportButton() const { return m_export; }
    //! One line per past meal, newest first.
    QListWidget *pastMeals() const { return m_past; }
    //! Why the log is off, or where the CSV went.
    QLabel *statusLabel() const { return m_status; }
    //! Writes every meal of the profile (the open one last) as CSV to `path`, atomically.
    VoidResult exportCsv(const QString &path);
    //! Smaller fonts for short screens (the Feed screen's compact layout).
    void setCompact(bool compact);

private:
    void refresh();
    void askAndExport();

    session::MealTracker &m_tracker;
    QLabel *m_summary = nullptr;
    QPushButton *m_endMeal = nullptr;
    QListWidget *m_past = nullptr;
    QPushButton *m_export = nullptr;
    QLabel *m_status = nullptr;
    QTimer m_minuteTimer; //!< the minutes of the open meal go on without an event
};

} // namespace spoonbot
