#include "export/samplesexport.h"

#include "export/exportschema.h"
#include "export/jsonrows.h"
#include "export/metricsexport.h"
#include "storage/atomicfile.h"

#include <QJsonArray>

namespace spoonbot {
namespace {

//! The curve's sample `i` in sampleColumns() order.
template <typename Cell>
void forEachCell(const ComparisonCurve &curve, qsizetype i, const Cell &cell)
{
    cell(curve.series[0][0][i].x());
    for (int k = 0; k < kQuantityCount; ++k)
        for (int j = 0; j < kJointCount; ++j)
            cell(curve.series[k][j][i].y());
}

qsizetype sampleCount(const ComparisonCurve &curve)
{
    return curve.ok() ? curve.series[0][0].size() : 0;
}

} // namespace

QByteArray samplesToCsv(const std::vector<ComparisonCurve> &curves)
{
    QByteArray csv = "curve,phase," + sampleColumns().join(QLatin1Char(',')).toLatin1() + '\n';
    for (const ComparisonCurve &curve : curves) {
        const QByteArray label = csvText(curve.label);
        for (qsizetype i = 0; i < sampleCount(curve); ++i) {
            csv += label + ',' + csvText(QString::fromStdString(curve.plan.phaseAt(curve.series[0][0][i].x())));
            forEachCell(curve, i, [&csv](double value) { csv += ',' + csvNumber(value); });
            csv += '\n';
        }
    }
    return csv;
}

QByteArray samplesToJson(const std::vector<ComparisonCurve> &curves, const QJsonObject &context)
{
    QJsonArray array;
    for (const ComparisonCurve &curve : curves) {
        QJsonObject object = curveHeadJson(curve);
        if (curve.ok()) {
            QJsonArray rows;
            for (qsizetype i = 0; i < sampleCount(curve); ++i) {
                QJsonArray row;
                forEachCell(curve, i, [&row](double value) { row.append(value); });
                rows.append(row);
            }
            object.insert("metrics", curveMetricsJson(curve, kAllJoints));
            object.insert("samples", rows);
        }
        array.append(object);
    }
    QJsonObject document = context;
    document.insert("schema", QLatin1String(kSamplesSchema));
    document.insert("units", sampleUnits());
    document.insert("columns", QJsonArray::fromStringList(sampleColumns()));
    document.insert("curves", array);
    return toJsonRows(document);
}

VoidResult saveSamplesCsv(const std::vector<ComparisonCurve> &curves, const QString &path)
{
    return writeFileAtomically(path, samplesToCsv(curves), QStringLiteral("the sample export"));
}

VoidResult saveSamplesJson(const std::vector<ComparisonCurve> &curves, const QString &path)
{
    return writeFileAtomically(path, samplesToJson(curves), QStringLiteral("the sample export"));
}

} // namespace spoonbot
