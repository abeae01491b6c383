#include "engineering/metricstable.h"

#include <QHeaderView>

#include <cmath>

namespace spoonbot {
namespace {

int columnOf(Quantity quantity)
{
    switch (quantity) {
    case Quantity::Position: return MetricsTable::LimitsColumn;
    case Quantity::Velocity: return MetricsTable::PeakVelocityColumn;
    case Quantity::Acceleration: return MetricsTable::PeakAccelColumn;
    case Quantity::Jerk: return MetricsTable::PeakJerkColumn;
    }
    return MetricsTable::LimitsColumn;
}

} // namespace

MetricsTable::MetricsTable(QWidget *parent) : QTableWidget(parent)
{
    setColumnCount(ColumnCount);
    setHorizontalHeaderLabels({tr("Curve"), tr("Joint"), tr("T [s]"), tr("peak |v| [°/s]"), tr("at t [s]"),
                               tr("peak |a| [°/s²]"), tr("peak |j| [°/s³]"), tr("v(0) [°/s]"), tr("v(T/2) [°/s]"),
                               tr("v(T) [°/s]"), tr("a(0) [°/s²]"), tr("a(T/2) [°/s²]"), tr("a(T) [°/s²]"),
                               tr("tilt [°]"), tr("spill [°]"), tr("limits")});
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setAlternatingRowColors(true);
    verticalHeader()->setVisible(false);
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setStretchLastSection(true);
    setAccessibleName(tr("Metrics of the compared curves"));
}

void MetricsTable::setCurves(const std::vector<ComparisonCurve> &curves,
                             const std::array<bool, kJointCount> &shownJoints)
{
    clearContents();
    setRowCount(0);
    for (const ComparisonCurve &curve : curves)
        addCurveRows(curve, shownJoints);
}

void MetricsTable::addCurveRows(const ComparisonCurve &curve, const std::array<bool, kJointCount> &shownJoints)
{
    if (!curve.ok()) {
        const int row = rowCount();
        insertRow(row);
        setItem(row, CurveColumn, new QTableWidgetItem(curve.label));
        auto *reason = new QTableWidgetItem(tr("not planned: %1").arg(QString::fromStdString(curve.error->message)));
        reason->setBackground(violationColour());
        reason->setToolTip(QString::fromStdString(curve.error->toString()));
        setItem(row, JointColumn, reason);
        setSpan(row, JointColumn, 1, ColumnCount - JointColumn);
        return;
    }
    for (int j = 0; j < kJointCount; ++j) {
        if (!shownJoints[static_cast<std::size_t>(j)])
            continue;
        const CurveJointMetrics &m = curve.metrics.joints[static_cast<std::size_t>(j)];
        const int row = rowCount();
        insertRow(row);
        setItem(row, CurveColumn, new QTableWidgetItem(curve.label));
        setItem(row, JointColumn, new QTableWidgetItem(tr("J%1").arg(j + 1)));
        setNumber(row, DurationColumn, curve.plan.durationS(), 3);
        setNumber(row, PeakVelocityColumn, m.peakVelocityDegS);
        setNumber(row, PeakVelocityTimeColumn, m.peakVelocityTS, 3);
        setNumber(row, PeakAccelColumn, m.peakAccelDegS2);
        setNumber(row, PeakJerkColumn, m.peakJerkDegS3);
        setNumber(row, VelocityStartColumn, m.start.vDegS);
        setNumber(row, VelocityMiddleColumn, m.middle.vDegS);
        setNumber(row, VelocityEndColumn, m.end.vDegS);
        setNumber(row, AccelStartColumn, m.start.aDegS2);
        setNumber(row, AccelMiddleColumn, m.middle.aDegS2);
        setNumber(row, AccelEndColumn, m.end.aDegS2);
        setNumber(row, TiltColumn, curve.metrics.maxTiltDeg, 1);
        setNumber(row, SpillColumn, curve.metrics.maxSpillAngleDeg, 1);
        setItem(row, LimitsColumn, new QTableWidgetItem(tr("within")));
        for (const LimitViolation &v : curve.metrics.violations)
            if (v.joint == j)
                markViolation(row, v);
    }
}

void MetricsTable::setNumber(int row, int column, double value, int decimals)
{
    const QString text = std::isfinite(value) ? QString::number(value, 'f', decimals) : tr("unbounded");
    auto *item = new QTableWidgetItem(text);
    item->setData(Qt::UserRole, value);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setItem(row, column, item);
}

void MetricsTable::markViolation(int row, const LimitViolation &violation)
{
    const QString why = QString::fromStdString(violation.toString());
    for (int column : {columnOf(violation.quantity), static_cast<int>(LimitsColumn)}) {
        QTableWidgetItem *cell = item(row, column);
        cell->setBackground(violationColour());
        cell->setToolTip(cell->toolTip().isEmpty() ? why : cell->toolTip() + QLatin1Char('\n') + why);
    }
    // One row may break several limits: list each quantity once.
    QTableWidgetItem *limits = item(row, LimitsColumn);
    QStringList broken = limits->data(Qt::UserRole).toStringList();
    const QString name = QString::fromLatin1(quantityName(violation.quantity));
    if (!broken.contains(name))
        broken << name;
    limits->setData(Qt::UserRole, broken);
    limits->setText(tr("broken: %1").arg(broken.join(QStringLiteral(", "))));
}

int MetricsTable::rowOf(const QString &label, int joint) const
{
    const QString jointText = tr("J%1").arg(joint + 1);
    for (int row = 0; row < rowCount(); ++row)
        if (item(row, CurveColumn)->text() == label && item(row, JointColumn)->text() == jointText)
            return row;
    return -1;
}

} // namespace spoonbot
