#pragma once
// Start and end velocity and acceleration of every joint (rest = all zero, the paper's case).

#include "trajectory/boundaryconditions.h"

#include <QTableWidget>

namespace spoonbot {

class BoundaryEditor : public QTableWidget
{
    Q_OBJECT
public:
    explicit BoundaryEditor(QWidget *parent = nullptr);

    //! The typed rates; a cell that is not a number counts as 0 and is marked.
    BoundaryConditions conditions() const;
    //! Sets the table without emitting changed().
    void setConditions(const BoundaryConditions &conditions);

signals:
    void changed();

private:
    void onItemChanged(QTableWidgetItem *item);
};

} // namespace spoonbot
