#include "engineering/engineeringscreen.h"

#include "compare/comparisonmodel.h"
#include "engineering/chartexport.h"
#include "engineering/compareinputspanel.h"
#include "engineering/curvecharts.h"
#include "engineering/exportname.h"
#include "engineering/measuredview.h"
#include "engineering/metricstable.h"
#include "export/samplesexport.h"

#include <QComboBox>
#include <QDate>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include <functional>

namespace spoonbot {

EngineeringScreen::EngineeringScreen(const RobotModel &model, QWidget *parent) : QWidget(parent)
{
    m_comparison = new ComparisonModel(model, this);
    m_inputs = new CompareInputsPanel(model, this);
    m_charts = new CurveCharts(this);
    m_metrics = new MetricsTable(this);
    m_measured = new MeasuredView(this);

    auto *scroll = new QScrollArea(this);
    scroll->setWidget(m_inputs);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(m_inputs->sizeHint().width() + 20);
    scroll->setAccessibleName(tr("Comparison inputs"));

    auto *splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(m_charts);
    splitter->addWidget(m_metrics);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    m_metrics->setMinimumHeight(170); // header and four rows, the Table VII comparison
    auto *compare = new QWidget(this);
    auto *compareLayout = new QVBoxLayout(compare);
    compareLayout->setContentsMargins(0, 0, 0, 0);
    compareLayout->addWidget(buildActions());
    compareLayout->addWidget(splitter, 1);

    m_tabs = new QTabWidget(this);
    m_tabs->addTab(compare, tr("Compare profiles"));
    m_tabs->addTab(m_measured, tr("Measured vs planned"));
    m_tabs->setAccessibleName(tr("Engineering views"));

    auto *layout = new QHBoxLayout(this);
    layout->addWidget(scroll);
    layout->addWidget(m_tabs, 1);

    connect(m_inputs, &CompareInputsPanel::changed, this, [this] { m_comparison->setInput(m_inputs->input()); });
    connect(m_inputs, &CompareInputsPanel::shownJointsChanged, this, &EngineeringScreen::showCurves);
    connect(m_inputs->tableVIIButton(), &QPushButton::clicked, this, &EngineeringScreen::applyTableVIIPreset);
    connect(m_comparison, &ComparisonModel::replanned, this, &EngineeringScreen::showCurves);
    applyTableVIIPreset();
}

EngineeringScreen::~EngineeringScreen() = default;

QString EngineeringScreen::statusText() const { return m_status->text(); }

QWidget *EngineeringScreen::buildActions()
{
    auto *bar = new QWidget(this);
    auto *row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);
    m_runCurve = new QComboBox(bar);
    m_runCurve->setAccessibleName(tr("Curve to run on the robot"));
    auto *curveLabel = new QLabel(tr("Curve to run:"), bar);
    curveLabel->setBuddy(m_runCurve);
    m_run = new QPushButton(tr("Run on robot"), bar);
    m_run->setAccessibleName(tr("Run the chosen curve on the robot"));
    m_moveToStart = new QPushButton(tr("Move to start"), bar);
    m_moveToStart->setAccessibleName(tr("Move the arm gently to where the chosen curve starts"));
    m_moveToStart->setVisible(false);
    row->addWidget(curveLabel);
    row->addWidget(m_runCurve);
    row->addWidget(m_run);
    row->addWidget(m_moveToStart);
    connect(m_run, &QPushButton::clicked, this, &EngineeringScreen::requestExecution);
    connect(m_moveToStart, &QPushButton::clicked, this, [this] {
        if (const JointPlan *plan = chosenPlan())
            emit moveToStartRequested(plan->at(0.0).q);
    });
    const struct
    {
        QString text;
        QString filter;
        QString suffix;
        std::function<VoidResult(const QString &)> write;
    } exports[] = {
        {tr("Export CSV…"), tr("CSV samples (*.csv)"), QStringLiteral("csv"), [this](const QString &p) { return exportCsv(p); }},
        {tr("Export JSON…"), tr("JSON samples and metrics (*.json)"), QStringLiteral("json"),
         [this](const QString &p) { return exportJson(p); }},
        {tr("Export PNG…"), tr("PNG image (*.png)"), QStringLiteral("png"), [this](const QString &p) { return exportCharts(p); }},
        {tr("Export SVG…"), tr("SVG drawing (*.svg)"), QStringLiteral("svg"), [this](const QString &p) { return exportCharts(p); }},
    };
    for (const auto &e : exports) {
        auto *button = new QPushButton(e.text, bar);
        button->setAccessibleName(e.text);
        row->addWidget(button);
        connect(button, &QPushButton::clicked, this, [this, e] { exportWithDialog(e.filter, e.suffix, e.write); });
    }
    row->addStretch(1);
    // The status has a line of its own and wraps: a long message must not widen the screen.
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_status->setAccessibleDescription(tr("Engineering status"));
    auto *actions = new QWidget(this);
    auto *lines = new QVBoxLayout(actions);
    lines->setContentsMargins(0, 0, 0, 0);
    lines->addWidget(bar);
    lines->addWidget(m_status);
    return actions;
}

void EngineeringScreen::showCurves()
{
    const auto shown = m_inputs->shownJoints();
    const auto &curves = m_comparison->curves();
    m_charts->setCurves(curves, shown);
    m_metrics->setCurves(curves, shown);
    const QString previous = m_runCurve->currentText();
    m_runCurve->clear();
    for (const ComparisonCurve &curve : curves)
        if (curve.ok())
            m_runCurve->addItem(curve.label);
    m_runCurve->setCurrentIndex(std::max(0, m_runCurve->findText(previous)));
    m_run->setEnabled(m_runCurve->count() > 0);
    const auto failed = std::count_if(curves.begin(), curves.end(), [](const ComparisonCurve &c) { return !c.ok(); });
    m_status->setText(failed > 0 ? tr("%1 of %2 curves could not be planned: see the table.").arg(failed).arg(curves.size())
                                 : tr("Planned %1 curves in %2 ms.").arg(curves.size()).arg(m_comparison->lastReplanMs(), 0, 'f', 1));
}

void EngineeringScreen::setSavedPoses(const QMap<QString, JointVector> &posesDeg)
{
    m_inputs->setSavedPoses(posesDeg);
}

void EngineeringScreen::setModel(const RobotModel &model)
{
    m_comparison->setRobot(model);
    m_inputs->setModel(model); // its changed() replans with the clamped input
}

void EngineeringScreen::setMeasured(const QVector<MeasuredSample> &samples)
{
    if (!m_executedPlan) {
        m_status->setText(tr("Telemetry arrived, but no curve was run from this screen."));
        return;
    }
    m_measured->setData(*m_executedPlan, samples, m_inputs->shownJoints());
    m_tabs->setCurrentWidget(m_measured);
}

void EngineeringScreen::applyTableVIIPreset()
{
    m_inputs->setInput(tableVIIInput(m_comparison->robot().homeDeg));
    m_inputs->setShownJoints({false, false, false, false, true});
    m_comparison->setInput(m_inputs->input());
    m_comparison->replanNow();
}

const JointPlan *EngineeringScreen::chosenPlan() const
{
    for (const ComparisonCurve &curve : m_comparison->curves()) {
        if (curve.ok() && curve.label == m_runCurve->currentText())
            return &curve.plan;
    }
    return nullptr;
}

void EngineeringScreen::requestExecution()
{
    const JointPlan *chosen = chosenPlan();
    if (!chosen)
        return;
    m_executedPlan = *chosen;
    const JointPlan plan = *chosen;
    ExecutablePlan executable;
    executable.durationS = plan.durationS();
    executable.at = [plan](double tS) { return plan.at(tS); };
    executable.phaseAt = [plan](double tS) { return plan.phaseAt(tS); };
    m_status->setText(tr("Asked the robot to run %1 (%2 s).").arg(m_runCurve->currentText()).arg(plan.durationS(), 0, 'f', 2));
    emit executeRequested(executable);
}

void EngineeringScreen::showRunResult(const VoidResult &result)
{
    // The link's one check that a move can fix: the plan starts away from where the arm is.
    const bool offStart = !result && result.error().code == ErrorCode::Infeasible && result.error().joint >= 0;
    m_moveToStart->setVisible(offStart);
    if (result)
        return;
    const QString why = QString::fromStdString(result.error().message);
    m_status->setToolTip(why);
    m_status->setText(offStart ? tr("The robot refused the curve: the arm is not where it starts (joint %1). "
                                    "Press Move to start, then Run on robot. (%2)")
                                     .arg(result.error().joint + 1)
                                     .arg(why)
                               : tr("The robot refused the curve: %1").arg(why));
}

void EngineeringScreen::showMoveToStartResult(const VoidResult &result)
{
    m_status->setText(result ? tr("Moving the arm gently to the start of %1…").arg(m_runCurve->currentText())
                             : tr("The arm cannot move to the start: %1").arg(QString::fromStdString(result.error().message)));
}

void EngineeringScreen::showAtStart()
{
    m_moveToStart->setVisible(false);
    m_status->setText(tr("The arm is at the start of %1. Press Run on robot.").arg(m_runCurve->currentText()));
}

VoidResult EngineeringScreen::exportCsv(const QString &path) const
{
    return saveSamplesCsv(m_comparison->curves(), path);
}

VoidResult EngineeringScreen::exportJson(const QString &path) const
{
    return saveSamplesJson(m_comparison->curves(), path);
}

VoidResult EngineeringScreen::exportCharts(const QString &path)
{
    // The charts as laid out on screen, at twice the pixels: sharp in a report.
    const PlotSize size{m_charts->size() * kChartPictureScale, double(kChartPictureScale)};
    return plotCurves(m_comparison->curves(), m_inputs->shownJoints(), path, size, tr("spoonbot profile comparison"));
}

void EngineeringScreen::exportWithDialog(const QString &filter, const QString &suffix,
                                         const std::function<VoidResult(const QString &)> &write)
{
    QFileDialog dialog(this, tr("Export"), m_exportDir, filter);
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix(suffix);
    dialog.selectFile(proposedExportName(m_comparison->curves(), suffix, QDate::currentDate()));
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return;
    // A native dialog may not add the suffix itself.
    const QString path = withSuffix(dialog.selectedFiles().first(), suffix);
    m_exportDir = QFileInfo(path).absolutePath();
    report(write(path), tr("Wrote %1.").arg(path));
}

void EngineeringScreen::report(const VoidResult &status, const QString &done)
{
    m_status->setText(status ? done : QString::fromStdString(status.error().message));
}

} // namespace spoonbot
