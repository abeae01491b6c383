#pragma once
// After a run: the planned joint angles against the firmware's setpoints and the measured
// angles (if any), with the largest deviations in words.

#include "compare/measuredsample.h"
#include "cycle/jointplan.h"

#include <QVector>
#include <QWidget>

#include <array>

class QChartView;
class QLabel;

namespace spoonbot {

class MeasuredView : public QWidget
{
    Q_OBJECT
public:
    explicit MeasuredView(QWidget *parent = nullptr);

    //! Shows `samples` against `plan` for the shown joints.
    void setData(const JointPlan &plan, const QVector<MeasuredSample> &samples,
                 const std::array<bool, kJointCount> &shownJoints);
    QString summaryText() const;
    QChartView *view() const { return m_view; }

private:
    QChartView *m_view = nullptr;
    QLabel *m_summary = nullptr;
};

} // namespace spoonbot
