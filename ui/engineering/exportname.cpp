#include "engineering/exportname.h"

#include <QRegularExpression>
#include <QStringList>

namespace spoonbot {

QString proposedExportName(const std::vector<ComparisonCurve> &curves, const QString &suffix, const QDate &date)
{
    QStringList labels;
    for (const ComparisonCurve &curve : curves)
        labels << curve.label;
    QString stem = labels.isEmpty() ? QStringLiteral("curves") : labels.join(QLatin1Char('+'));
    stem.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9+:_.-]+")), QStringLiteral("-"));
    stem.replace(QLatin1Char(':'), QLatin1Char('-')); // poly:11 → poly-11
    stem.remove(QRegularExpression(QStringLiteral("-+$")));
    stem.replace(QRegularExpression(QStringLiteral("-\\+")), QStringLiteral("+"));
    return QStringLiteral("%1-%2.%3").arg(stem, date.toString(Qt::ISODate), suffix);
}

QString withSuffix(const QString &path, const QString &suffix)
{
    const QString dotted = QLatin1Char('.') + suffix;
    return path.endsWith(dotted, Qt::CaseInsensitive) ? path : path + dotted;
}

} // namespace spoonbot
