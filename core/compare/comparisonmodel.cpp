#include "compare/comparisonmodel.h"

#include <QElapsedTimer>

namespace spoonbot {

ComparisonModel::ComparisonModel(const RobotModel &model, QObject *parent)
    : QObject(parent), m_robot(model), m_planner(model)
{
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kReplanDebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &ComparisonModel::replanNow);
}

void ComparisonModel::setRobot(const RobotModel &model)
{
    m_robot = model;
    m_planner = ComparisonPlanner(model);
    m_debounce.start();
}

void ComparisonModel::setInput(const ComparisonInput &input)
{
    m_input = input;
    m_debounce.start();
}

void ComparisonModel::replanNow()
{
    m_debounce.stop();
    QElapsedTimer clock;
    clock.start();
    m_curves = m_planner.plan(m_input);
    m_lastReplanMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    emit replanned();
}

} // namespace spoonbot
