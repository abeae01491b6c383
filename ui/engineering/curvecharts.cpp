#include "engineering/curvecharts.h"

#include <QChart>
#include <QChartView>
#include <QGridLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace spoonbot {
namespace {

//! One colour per curve (colour-blind safe Okabe-Ito order), one dash pattern per joint.
const QColor kCurveColours[] = {QColor(0, 114, 178), QColor(213, 94, 0), QColor(0, 158, 115),
                                QColor(204, 121, 167), QColor(230, 159, 0), QColor(86, 180, 233),
                                QColor(0, 0, 0), QColor(240, 228, 66)};
const Qt::PenStyle kJointStyles[kJointCount] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine,
                                                Qt::DashDotDotLine};

QString chartTitle(Quantity quantity)
{
    switch (quantity) {
    case Quantity::Position: return QObject::tr("position q [°]");
    case Quantity::Velocity: return QObject::tr("velocity v [°/s]");
    case Quantity::Acceleration: return QObject::tr("acceleration a [°/s²]");
    case Quantity::Jerk: return QObject::tr("jerk j [°/s³]");
    }
    return {};
}

QString symbolOf(int quantity)
{
    static const char *const symbols[kQuantityCount] = {"q", "v", "a", "j"};
    return QString::fromLatin1(symbols[quantity]);
}

QString unitText(int quantity)
{
    static const char *const units[kQuantityCount] = {"°", "°/s", "°/s²", "°/s³"};
    return QString::fromUtf8(units[quantity]);
}

} // namespace

CurveCharts::CurveCharts(QWidget *parent) : QWidget(parent)
{
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    for (int k = 0; k < kQuantityCount; ++k) {
        auto *chart = new QChart;
        const auto quantity = static_cast<Quantity>(k);
        chart->setTitle(chartTitle(quantity));
        chart->setMargins(QMargins(4, 4, 4, 4));
        // The colours and dashes mean the same on all four charts: one legend is enough
        // and leaves the others their width.
        chart->legend()->setAlignment(Qt::AlignRight);
        chart->legend()->setVisible(k == 0);
        m_charts[k].timeAxis = new QValueAxis;
        m_charts[k].timeAxis->setTitleText(tr("time t [s]"));
        m_charts[k].timeAxis->setLabelFormat(QStringLiteral("%.1f"));
        m_charts[k].valueAxis = new QValueAxis;
        // The chart's title names the quantity; the short axis title fits the chart's height.
        m_charts[k].valueAxis->setTitleText(QStringLiteral("%1 [%2]").arg(symbolOf(k), unitText(k)));
        m_charts[k].valueAxis->setLabelFormat(QStringLiteral("%.3g"));
        chart->addAxis(m_charts[k].timeAxis, Qt::AlignBottom);
        chart->addAxis(m_charts[k].valueAxis, Qt::AlignLeft);
        m_views[k] = new QChartView(chart, this);
        m_views[k]->setRenderHint(QPainter::Antialiasing);
        m_views[k]->setMinimumSize(260, 200);
        m_views[k]->setAccessibleName(tr("%1 chart").arg(chartTitle(quantity)));
        grid->addWidget(m_views[k], k / 2, k % 2);
    }
    m_hover = new QLabel(tr("Point at a curve to read its value."), this);
    m_hover->setAccessibleName(tr("Curve read-out"));
    grid->addWidget(m_hover, 2, 0, 1, 2);
}

void CurveCharts::setCurves(const std::vector<ComparisonCurve> &curves,
                            const std::array<bool, kJointCount> &shownJoints)
{
    QStringList labels;
    for (const ComparisonCurve &curve : curves)
        labels << curve.label;
    if (labels != m_labels)
        rebuildSeries(curves);
    for (int k = 0; k < kQuantityCount; ++k) {
        for (std::size_t c = 0; c < curves.size(); ++c)
            for (int j = 0; j < kJointCount; ++j) {
                QLineSeries *series = m_charts[k].series[c * kJointCount + static_cast<std::size_t>(j)];
                series->replace(curves[c].series[k][j]);
                series->setVisible(curves[c].ok() && shownJoints[static_cast<std::size_t>(j)]);
            }
        fitAxes(k);
    }
}

void CurveCharts::rebuildSeries(const std::vector<ComparisonCurve> &curves)
{
    m_labels.clear();
    for (int k = 0; k < kQuantityCount; ++k) {
        QChart *chart = m_views[k]->chart();
        chart->removeAllSeries();
        m_charts[k].series.clear();
        for (std::size_t c = 0; c < curves.size(); ++c) {
            for (int j = 0; j < kJointCount; ++j) {
                auto *series = new QLineSeries;
                series->setName(tr("%1 J%2").arg(curves[c].label).arg(j + 1));
                QPen pen(kCurveColours[c % std::size(kCurveColours)], 2.0, kJointStyles[j]);
                series->setPen(pen);
                chart->addSeries(series);
                series->attachAxis(m_charts[k].timeAxis);
                series->attachAxis(m_charts[k].valueAxis);
                connect(series, &QLineSeries::hovered, this, [this, series, k](const QPointF &point, bool state) {
                    if (state)
                        m_hover->setText(tr("%1: t = %2 s, %3 = %4 %5")
                                             .arg(series->name())
                                             .arg(point.x(), 0, 'f', 2)
                                             .arg(symbolOf(k))
                                             .arg(point.y(), 0, 'f', 2)
                                             .arg(unitText(k)));
                });
                m_charts[k].series.push_back(series);
            }
        }
    }
    for (const ComparisonCurve &curve : curves)
        m_labels << curve.label;
}

void CurveCharts::fitAxes(int quantity)
{
    double tMax = 0.0, yMin = 0.0, yMax = 0.0;
    bool any = false;
    for (QLineSeries *series : m_charts[quantity].series) {
        if (!series->isVisible() || series->count() == 0)
            continue;
        for (const QPointF &p : series->points()) {
            tMax = std::max(tMax, p.x());
            yMin = any ? std::min(yMin, p.y()) : p.y();
            yMax = any ? std::max(yMax, p.y()) : p.y();
            any = true;
        }
    }
    // A flat curve still needs a visible band around its value.
    const double pad = std::max(1e-3, 0.05 * (yMax - yMin));
    m_charts[quantity].timeAxis->setRange(0.0, any ? std::max(tMax, 1e-3) : 1.0);
    m_charts[quantity].valueAxis->setRange(yMin - pad, yMax + pad);
    m_charts[quantity].valueAxis->applyNiceNumbers();
}

QList<QLineSeries *> CurveCharts::visibleSeries(Quantity quantity) const
{
    QList<QLineSeries *> visible;
    for (QLineSeries *series : m_charts[static_cast<std::size_t>(quantity)].series)
        if (series->isVisible())
            visible << series;
    return visible;
}

QString CurveCharts::hoverText() const
{
    return m_hover->text();
}

void CurveCharts::setReadoutVisible(bool visible)
{
    m_hover->setVisible(visible);
}

} // namespace spoonbot
