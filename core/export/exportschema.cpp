#include "export/exportschema.h"

#include "common/types.h"

#include <QLocale>

#include <cmath>

namespace spoonbot {
namespace {

constexpr const char *kSymbols[] = {"q", "v", "a", "j"};
constexpr const char *kColumnUnits[] = {"deg", "deg_s", "deg_s2", "deg_s3"};
constexpr const char *kUnits[] = {"deg", "deg/s", "deg/s^2", "deg/s^3"};

} // namespace

QStringList sampleColumns()
{
    QStringList columns{QStringLiteral("t_s")};
    for (int k = 0; k < 4; ++k)
        for (int j = 1; j <= kJointCount; ++j)
            columns << QStringLiteral("%1%2_%3").arg(QLatin1String(kSymbols[k])).arg(j).arg(QLatin1String(kColumnUnits[k]));
    return columns;
}

QJsonObject sampleUnits()
{
    QJsonObject units{{QStringLiteral("t"), QStringLiteral("s")}};
    for (int k = 0; k < 4; ++k)
        units.insert(QLatin1String(kSymbols[k]), QLatin1String(kUnits[k]));
    return units;
}

QJsonObject metricsUnits()
{
    QJsonObject units{{QStringLiteral("s"), QStringLiteral("s")},
                      {QStringLiteral("mm_s"), QStringLiteral("mm/s")},
                      {QStringLiteral("mm_s2"), QStringLiteral("mm/s^2")}};
    for (int k = 0; k < 4; ++k)
        units.insert(QLatin1String(kColumnUnits[k]), QLatin1String(kUnits[k]));
    return units;
}

QByteArray csvNumber(double value)
{
    return std::isfinite(value) ? QString::number(value, 'g', QLocale::FloatingPointShortest).toLatin1() : QByteArray();
}

QByteArray csvText(const QString &text)
{
    QByteArray bytes = text.toUtf8();
    if (!bytes.contains(',') && !bytes.contains('"') && !bytes.contains('\n'))
        return bytes;
    return '"' + bytes.replace("\"", "\"\"") + '"';
}

QJsonValue jsonNumber(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue();
}

} // namespace spoonbot
