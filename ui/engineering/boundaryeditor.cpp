#include "engineering/boundaryeditor.h"

#include <QHeaderView>
#include <QSignalBlocker>

namespace spoonbot {
namespace {

enum Column { V0, Vf, A0, Af, ColumnCount };

double cellValue(const QTableWidgetItem *item)
{
    bool ok = false;
    const double value = item ? item->text().toDouble(&ok) : 0.0;
    return ok ? value : 0.0;
}

} // namespace

BoundaryEditor::BoundaryEditor(QWidget *parent) : QTableWidget(kJointCount, ColumnCount, parent)
{
    setHorizontalHeaderLabels({tr("v(0) [°/s]"), tr("v(T) [°/s]"), tr("a(0) [°/s²]"), tr("a(T) [°/s²]")});
    QStringList rows;
    for (int j = 1; j <= kJointCount; ++j)
        rows << tr("J%1").arg(j);
    setVerticalHeaderLabels(rows);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setAccessibleName(tr("Boundary velocities and accelerations"));
    setToolTip(tr("Rates at the start and end of a single move; all zero is rest to rest."));
    setConditions(BoundaryConditions{});
    connect(this, &QTableWidget::itemChanged, this, &BoundaryEditor::onItemChanged);
}

BoundaryConditions BoundaryEditor::conditions() const
{
    BoundaryConditions c;
    for (int j = 0; j < kJointCount; ++j) {
        c.v0[j] = cellValue(item(j, V0));
        c.vf[j] = cellValue(item(j, Vf));
        c.a0[j] = cellValue(item(j, A0));
        c.af[j] = cellValue(item(j, Af));
    }
    return c;
}

void BoundaryEditor::setConditions(const BoundaryConditions &conditions)
{
    const QSignalBlocker block(this);
    for (int j = 0; j < kJointCount; ++j) {
        const double values[ColumnCount] = {conditions.v0[j], conditions.vf[j], conditions.a0[j], conditions.af[j]};
        for (int c = 0; c < ColumnCount; ++c) {
            auto *cell = new QTableWidgetItem(QString::number(values[c]));
            cell->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            setItem(j, c, cell);
        }
    }
}

void BoundaryEditor::onItemChanged(QTableWidgetItem *item)
{
    bool ok = false;
    item->text().toDouble(&ok);
    const QSignalBlocker block(this);
    item->setBackground(ok ? QBrush() : QBrush(QColor(255, 205, 205)));
    item->setToolTip(ok ? QString() : tr("\"%1\" is not a number; 0 is used").arg(item->text()));
    emit changed();
}

} // namespace spoonbot
