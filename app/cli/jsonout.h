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

//! Writes `object` to stdout as JSON, indented, each array of plain values on one line.
void printJson(const QJsonObject &object);
//! Writes `bytes` to stdout as they are.
void printBytes(const QByteArray &bytes);

//! "v1, v2, ..." with `decimals` digits after the point.
QString joinNumbers(const Eigen::VectorXd &values, int decimals);

} // namespace spoonbot::cli
