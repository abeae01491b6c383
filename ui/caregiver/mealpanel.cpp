#include "caregiver/mealpanel.h"

#include "plainwords.h"
#include "session/mealcsv.h"
#include "storage/atomicfile.h"

#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace spoonbot {

namespace {

//! How often the minutes of the open meal are redrawn [ms].
constexpr int kMinuteRefreshMs = 15000;
constexpr int kTouchHeightPx = 44;

QString bowlsText(const session::MealRecord &meal)
{
    QStringList parts;
    for (int b = 0; b < session::kBowlCount; ++b) {
        if (const int n = meal.bitesOf(b); n > 0)
            parts << MealPanel::tr("bowl %1: %2").arg(b + 1).arg(n);
    }
    return parts.join(QStringLiteral(" · "));
}

QString localTime(qint64 ms) { return QDateTime::fromMSecsSinceEpoch(ms).toString(QStringLiteral("ddd d MMM HH:mm")); }

} // namespace

MealPanel::MealPanel(session::MealTracker &tracker, QWidget *parent)
    : QGroupBox(tr("Meal"), parent)
    , m_tracker(tracker)
{
    m_summary = new QLabel(this);
    m_summary->setAccessibleName(tr("This meal"));
    m_summary->setWordWrap(true);
    m_endMeal = new QPushButton(tr("End meal"), this);
    m_endMeal->setAccessibleName(tr("End meal"));
    m_endMeal->setToolTip(tr("The next Feed starts a new meal (so does half an hour without Feed)"));
    m_past = new QListWidget(this);
    m_past->setAccessibleName(tr("Past meals"));
    m_export = new QPushButton(tr("Export CSV…"), this);
    m_export->setAccessibleName(tr("Export the meals as CSV"));
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    for (QPushButton *b : {m_endMeal, m_export})
        b->setMinimumHeight(kTouchHeightPx);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_summary);
    layout->addWidget(m_endMeal);
    layout->addWidget(new QLabel(tr("Past meals:"), this));
    layout->addWidget(m_past, 1);
    layout->addWidget(m_export);
    layout->addWidget(m_status);

    connect(m_endMeal, &QPushButton::clicked, &m_tracker, &session::MealTracker::endMeal);
    connect(m_export, &QPushButton::clicked, this, &MealPanel::askAndExport);
    connect(&m_tracker, &session::MealTracker::mealChanged, this, &MealPanel::refresh);
    connect(&m_tracker, &session::MealTracker::loggingFailed, m_status, &QLabel::setText);
    connect(&m_minuteTimer, &QTimer::timeout, this, &MealPanel::refresh);
    m_minuteTimer.start(kMinuteRefreshMs);
    refresh();
}

void MealPanel::setCompact(bool compact)
{
    QFont f = font();
    f.setPointSizeF(QApplication::font().pointSizeF() * (compact ? 1.0 : 1.3));
    setFont(f);
}

void MealPanel::refresh()
{
    std::optional<session::MealRecord> meal = m_tracker.currentMeal();
    if (meal && m_tracker.currentBite())
        meal->bites.push_back(*m_tracker.currentBite()); // the bite on its way counts
    if (!meal) {
        m_summary->setText(tr("No meal in progress: the first Feed starts one."));
    } else {
        const int minutes = static_cast<int>(meal->minutes(m_tracker.nowMs()));
        QString text = tr("Bites: %1 · %2 min").arg(meal->bites.size()).arg(minutes);
        if (const QString bowls = bowlsText(*meal); !bowls.isEmpty())
            text += QLatin1Char('\n') + bowls;
        text += QLatin1Char('\n') + tr("Stops: %1").arg(meal->stops());
        if (meal->rests > 0)
            text += QStringLiteral(" · ") + tr("Rests: %1").arg(meal->rests);
        m_summary->setText(text);
    }
    m_endMeal->setEnabled(meal.has_value() && !m_tracker.currentBite());
    m_past->clear();
    const std::vector<session::MealRecord> &past = m_tracker.pastMeals();
    for (auto it = past.rbegin(); it != past.rend(); ++it) {
        m_past->addItem(tr("%1 · %2 min · bites: %3 · stops: %4")
                            .arg(localTime(it->startMs))
                            .arg(static_cast<int>(it->minutes(it->startMs)))
                            .arg(it->bites.size())
                            .arg(it->stops()));
    }
    // Between bites only: the file is written on this thread, which also streams the motion.
    m_export->setEnabled((meal.has_value() || !past.empty()) && !m_tracker.currentBite());
}

VoidResult MealPanel::exportCsv(const QString &path)
{
    std::vector<session::MealRecord> meals = m_tracker.pastMeals();
    if (m_tracker.currentMeal())
        meals.push_back(*m_tracker.currentMeal());
    VoidResult saved = writeFileAtomically(path, session::mealsToCsv(meals), tr("the meals"));
    m_status->setText(saved ? tr("Saved to %1 (meals: %2)").arg(QDir::toNativeSeparators(path)).arg(meals.size())
                            : tr("Not saved: %1").arg(plainSaveReason(saved.error())));
    return saved;
}

void MealPanel::askAndExport()
{
    const QString name = m_tracker.currentMeal() ? m_tracker.currentMeal()->profile
                                                 : m_tracker.pastMeals().back().profile;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the meals"),
                                                      QDir::home().filePath(name + QStringLiteral("-meals.csv")),
                                                      tr("CSV files (*.csv)"), nullptr,
                                                      QFileDialog::DontUseNativeDialog);
    if (!path.isEmpty())
        exportCsv(path);
}

} // namespace spoonbot
