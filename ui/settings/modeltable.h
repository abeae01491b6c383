#pragma once
// One table of the robot configuration: a row per joint, a column per numeric field of the
// RobotModel (DH parameters, limits, calibration). Fills from a model and writes its cells
// back into one; validating the result is the caller's (validateRobotModel).

#include "robot/robotmodel.h"

#include <QTableWidget>

#include <vector>

namespace spoonbot {

struct ModelColumn
{
    const char *title;                              //!< QT_TRANSLATE_NOOP("spoonbot::ModelTable", "… [unit]")
    double &(*field)(RobotModel &model, std::size_t joint); //!< the field this column edits
};

class ModelTable : public QTableWidget
{
    Q_OBJECT

public:
    ModelTable(std::vector<ModelColumn> columns, QWidget *parent = nullptr);

    void fill(const RobotModel &model);
    //! Writes every cell into `model`; empty on success, else which cell is not a number.
    QString readInto(RobotModel &model) const;

private:
    std::vector<ModelColumn> m_columns;
};

//! The DH table (paper eq. 9): a, alpha, d, theta offset.
std::vector<ModelColumn> dhColumns();
//! Joint limits and servo calibration.
std::vector<ModelColumn> limitColumns();

} // namespace spoonbot
