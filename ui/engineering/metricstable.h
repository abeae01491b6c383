#pragma once
// The metrics of every curve and shown joint: peaks, values at 0, T/2 and T, tilt and spill,
// with limit violations highlighted and explained in the cell's tooltip.

#include "compare/comparisoncurve.h"

#include <QTableWidget>

#include <array>
#include <vector>

namespace spoonbot {

class MetricsTable : public QTableWidget
{
    Q_OBJECT
public:
    enum Column {
        CurveColumn,
        JointColumn,
        DurationColumn,
        PeakVelocityColumn,
        PeakVelocityTimeColumn,
        PeakAccelColumn,
        PeakJerkColumn,
        VelocityStartColumn,
        VelocityMiddleColumn,
        VelocityEndColumn,
        AccelStartColumn,
        AccelMiddleColumn,
        AccelEndColumn,
        TiltColumn,
        SpillColumn,
        LimitsColumn,
        ColumnCount
    };

    explicit MetricsTable(QWidget *parent = nullptr);

    void setCurves(const std::vector<ComparisonCurve> &curves, const std::array<bool, kJointCount> &shownJoints);

    //! Row of `label`'s joint (0-based), or -1 if not shown.
    int rowOf(const QString &label, int joint) const;

    //! Highlight of a cell that breaks a limit.
    static QColor violationColour() { return QColor(255, 205, 205); }

private:
    void addCurveRows(const ComparisonCurve &curve, const std::array<bool, kJointCount> &shownJoints);
    void setNumber(int row, int column, double value, int decimals = 2);
    void markViolation(int row, const LimitViolation &violation);
};

} // namespace spoonbot
