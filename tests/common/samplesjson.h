#pragma once
// Reading spoonbot.samples/1 and spoonbot.metrics/1 documents in tests.

#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

namespace spoonbot::test {

//! Curve `index` of a samples or metrics document.
inline QJsonObject curveOf(const QJsonObject &document, int index = 0)
{
    return document.value(QStringLiteral("curves")).toArray().at(index).toObject();
}

//! The value of `column` ("t_s", "q5_deg", ...) in sample `row` of curve `curve`.
inline double sampleValue(const QJsonObject &document, int row, const QString &column, int curve = 0)
{
    QStringList columns;
    for (const QJsonValue &name : document.value(QStringLiteral("columns")).toArray())
        columns << name.toString();
    const QJsonArray samples = curveOf(document, curve).value(QStringLiteral("samples")).toArray();
    return samples.at(row).toArray().at(columns.indexOf(column)).toDouble(qQNaN());
}

//! The metrics of joint `joint` (1-based) of curve `curve`.
inline QJsonObject jointMetrics(const QJsonObject &document, int joint, int curve = 0)
{
    for (const QJsonValue &j : curveOf(document, curve)[QStringLiteral("metrics")][QStringLiteral("joints")].toArray())
        if (j[QStringLiteral("joint")].toInt() == joint)
            return j.toObject();
    return {};
}

} // namespace spoonbot::test
