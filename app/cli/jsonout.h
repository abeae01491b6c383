#pragma once
// Small helpers for the JSON and text outputs.

#include "common/types.h"

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>

namespace spoonbot::cli {

template <typename Vector>
QJsonArray toJsonArray(const Vector &values)
{
    QJsonArray array;
    for (Eigen::Index i = 0; i < values.size(); ++i)
        array.append(values[i]);
    return array;
}

//! Writes `object` as indented JSON to stdout.
void printJson(const QJsonObject &object);

//! "v1, v2, ..." with `decimals` digits after the point.
QString joinNumbers(const Eigen::VectorXd &values, int decimals);

} // namespace spoonbot::cli
