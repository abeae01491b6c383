#include "engineering/measuredview.h"

#include "compare/trackingsummary.h"

#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QLineSeries>
#include <QValueAxis>
#include <QVBoxLayout>

namespace spoonbot {

namespace {

const QColor kPlannedColour(0x15, 0x65, 0xc0);  // blue
const QColor kSetpointColour(0xe6, 0x51, 0x00); // orange
const QColor kMeasuredColour(0x2e, 0x7d, 0x32); // green

} // namespace

MeasuredView::MeasuredView(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    m_view = new QChartView(new QChart, this);
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->chart()->setTitle(tr("Measured vs planned joint angle"));
    m_view->setAccessibleName(tr("Measured versus planned chart"));
    m_summary = new QLabel(tr("Run a curve on the robot to compare what it did with the plan."), this);
    m_summary->setWordWrap(true);
    m_summary->setAccessibleDescription(tr("Tracking summary")); // read by its text, which changes
    layout->addWidget(m_view, 1);
    layout->addWidget(m_summary);
}

void MeasuredView::setData(const JointPlan &plan, const QVector<MeasuredSample> &samples,
                           const std::array<bool, kJointCount> &shownJoints)
{
    QChart *chart = m_view->chart();
    chart->removeAllSeries();
    for (QAbstractAxis *axis : chart->axes())
        chart->removeAxis(axis);
    auto *timeAxis = new QValueAxis;
    timeAxis->setTitleText(tr("time t [s]"));
    auto *angleAxis = new QValueAxis;
    angleAxis->setTitleText(tr("joint angle q [°]"));
    chart->addAxis(timeAxis, Qt::AlignBottom);
    chart->addAxis(angleAxis, Qt::AlignLeft);

    double yMin = 0.0, yMax = 0.0, tMax = plan.durationS();
    bool any = false;
    // Each kind of curve has its own colour and dash (a pen set by hand is not themed, so
    // without a colour every curve would be black); later joints are lighter shades.
    int shownIndex = 0;
    const auto add = [&](const QString &name, const QList<QPointF> &points, const QColor &colour, Qt::PenStyle style) {
        auto *series = new QLineSeries;
        series->setName(name);
        QPen pen(colour.lighter(100 + 30 * shownIndex));
        pen.setStyle(style);
        pen.setWidthF(2.0);
        series->setPen(pen);
        series->replace(points);
        chart->addSeries(series);
        series->attachAxis(timeAxis);
        series->attachAxis(angleAxis);
        for (const QPointF &p : points) {
            yMin = any ? std::min(yMin, p.y()) : p.y();
            yMax = any ? std::max(yMax, p.y()) : p.y();
            tMax = std::max(tMax, p.x());
            any = true;
        }
    };
    for (int j = 0; j < kJointCount; ++j) {
        if (!shownJoints[static_cast<std::size_t>(j)])
            continue;
        QList<QPointF> planned, setpoint, actual;
        for (const MeasuredSample &s : samples) {
            planned.append(QPointF(s.tS, plan.at(s.tS).q[j]));
            setpoint.append(QPointF(s.tS, s.setpointDeg[j]));
            if (s.actualDeg)
                actual.append(QPointF(s.tS, (*s.actualDeg)[j]));
        }
        add(tr("J%1 planned").arg(j + 1), planned, kPlannedColour, Qt::SolidLine);
        add(tr("J%1 setpoint").arg(j + 1), setpoint, kSetpointColour, Qt::DashLine);
        if (!actual.isEmpty())
            add(tr("J%1 measured").arg(j + 1), actual, kMeasuredColour, Qt::DotLine);
        ++shownIndex;
    }
    const double pad = std::max(1.0, 0.05 * (yMax - yMin));
    timeAxis->setRange(0.0, std::max(tMax, 1e-3));
    angleAxis->setRange(yMin - pad, yMax + pad);
    angleAxis->applyNiceNumbers();

    const TrackingSummary summary = summarizeTracking(plan, samples);
    QString text = tr("%1 samples over %2 s. Largest setpoint deviation from the plan: %3° (J%4).")
                       .arg(summary.samples)
                       .arg(summary.durationS, 0, 'f', 2);
    Eigen::Index worst = 0;
    const double setpointError = summary.maxSetpointErrorDeg.maxCoeff(&worst);
    text = text.arg(setpointError, 0, 'f', 2).arg(worst + 1);
    if (summary.maxActualErrorDeg) {
        const double actualError = summary.maxActualErrorDeg->maxCoeff(&worst);
        text += tr(" Largest measured deviation: %1° (J%2).").arg(actualError, 0, 'f', 2).arg(worst + 1);
    } else {
        text += tr(" The arm reports no measured angles.");
    }
    text += tr(" IMU: largest deviation from 1 g is %1 m/s².").arg(summary.maxAccelDeviationMS2, 0, 'f', 2);
    m_summary->setText(text);
}

QString MeasuredView::summaryText() const
{
    return m_summary->text();
}

} // namespace spoonbot
