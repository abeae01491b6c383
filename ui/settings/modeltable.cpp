#include "settings/modeltable.h"

#include <QHeaderView>

namespace spoonbot {

namespace {

//! Row height [px]: a cell large enough to tap and edit.
constexpr int kRowHeightPx = 32;

} // namespace

ModelTable::ModelTable(std::vector<ModelColumn> columns, QWidget *parent)
    : QTableWidget(kJointCount, static_cast<int>(columns.size()), parent)
    , m_columns(std::move(columns))
{
    QStringList titles;
    for (const ModelColumn &c : m_columns)
        titles << tr(c.title);
    setHorizontalHeaderLabels(titles);
    QStringList rows;
    for (int j = 0; j < kJointCount; ++j)
        rows << tr("Joint %1").arg(j + 1);
    setVerticalHeaderLabels(rows);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    verticalHeader()->setDefaultSectionSize(kRowHeightPx);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Five rows always fit: the table is as tall as its content, never scrolled.
    setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ModelTable::fill(const RobotModel &model)
{
    RobotModel copy = model;
    for (int j = 0; j < kJointCount; ++j) {
        for (std::size_t c = 0; c < m_columns.size(); ++c) {
            const double value = m_columns[c].field(copy, static_cast<std::size_t>(j));
            // Shortest exact text: applying an untouched table changes nothing.
            const QString text = QString::number(value, 'g', QLocale::FloatingPointShortest);
            setItem(j, static_cast<int>(c), new QTableWidgetItem(text));
        }
    }
}

QString ModelTable::readInto(RobotModel &model) const
{
    for (int j = 0; j < kJointCount; ++j) {
        for (std::size_t c = 0; c < m_columns.size(); ++c) {
            const QString text = item(j, static_cast<int>(c))->text();
            bool ok = false;
            const double value = text.trimmed().toDouble(&ok);
            if (!ok)
                return tr("Joint %1, %2: \"%3\" is not a number.").arg(j + 1).arg(tr(m_columns[c].title), text);
            m_columns[c].field(model, static_cast<std::size_t>(j)) = value;
        }
    }
    return {};
}

std::vector<ModelColumn> dhColumns()
{
    return {
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "a [mm]"), [](RobotModel &m, std::size_t j) -> double & { return m.dh[j].aMm; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "α [°]"), [](RobotModel &m, std::size_t j) -> double & { return m.dh[j].alphaDeg; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "d [mm]"), [](RobotModel &m, std::size_t j) -> double & { return m.dh[j].dMm; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "θ offset [°]"),
         [](RobotModel &m, std::size_t j) -> double & { return m.dh[j].thetaOffsetDeg; }},
    };
}

std::vector<ModelColumn> limitColumns()
{
    return {
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "Min [°]"), [](RobotModel &m, std::size_t j) -> double & { return m.limits[j].minDeg; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "Max [°]"), [](RobotModel &m, std::size_t j) -> double & { return m.limits[j].maxDeg; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "Velocity [°/s]"),
         [](RobotModel &m, std::size_t j) -> double & { return m.limits[j].maxVelocityDegS; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "Acceleration [°/s²]"),
         [](RobotModel &m, std::size_t j) -> double & { return m.limits[j].maxAccelDegS2; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "Jerk [°/s³]"),
         [](RobotModel &m, std::size_t j) -> double & { return m.limits[j].maxJerkDegS3; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "Zero pulse [µs]"),
         [](RobotModel &m, std::size_t j) -> double & { return m.calibration[j].zeroPulseUs; }},
        {QT_TRANSLATE_NOOP("spoonbot::ModelTable", "µs per °"),
         [](RobotModel &m, std::size_t j) -> double & { return m.calibration[j].usPerDeg; }},
    };
}

} // namespace spoonbot
