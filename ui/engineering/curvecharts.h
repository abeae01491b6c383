#pragma once
// Four charts (q, v, a, jerk against time) with one series per curve and shown joint. The
// series are kept and refilled with replace() on every replan; they are only rebuilt when
// the set of curves changes.

#include "common/error.h"
#include "compare/comparisoncurve.h"

#include <QWidget>

#include <array>
#include <vector>

class QChartView;
class QLabel;
class QLineSeries;
class QValueAxis;

namespace spoonbot {

class CurveCharts : public QWidget
{
    Q_OBJECT
public:
    explicit CurveCharts(QWidget *parent = nullptr);

    //! Shows `curves` for the joints flagged in `shownJoints` (0-based).
    void setCurves(const std::vector<ComparisonCurve> &curves, const std::array<bool, kJointCount> &shownJoints);

    //! The visible series of one chart, in curve then joint order.
    QList<QLineSeries *> visibleSeries(Quantity quantity) const;
    QChartView *view(Quantity quantity) const { return m_views[static_cast<std::size_t>(quantity)]; }
    //! What the pointer last hovered: "septic J5: t = 3.00 s, v = 37.00 deg/s".
    QString hoverText() const;
    //! Shows or hides the hover read-out line (a picture of the charts has none).
    void setReadoutVisible(bool visible);

private:
    struct Chart
    {
        QValueAxis *timeAxis = nullptr;
        QValueAxis *valueAxis = nullptr;
        std::vector<QLineSeries *> series; //!< curve * kJointCount + joint
    };

    void rebuildSeries(const std::vector<ComparisonCurve> &curves);
    void fitAxes(int quantity);

    std::array<QChartView *, kQuantityCount> m_views{};
    std::array<Chart, kQuantityCount> m_charts{};
    QStringList m_labels; //!< curve labels the series were built for
    QLabel *m_hover = nullptr;
};

} // namespace spoonbot
