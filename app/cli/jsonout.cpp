#include "jsonout.h"

#include "export/jsonrows.h"

#include <QTextStream>

#include <cstdio>

namespace spoonbot::cli {

void printJson(const QJsonObject &object)
{
    printBytes(toJsonRows(object));
}

void printBytes(const QByteArray &bytes)
{
    std::fwrite(bytes.constData(), 1, std::size_t(bytes.size()), stdout);
    std::fflush(stdout);
}

QString joinNumbers(const Eigen::VectorXd &values, int decimals)
{
    QStringList parts;
    for (Eigen::Index i = 0; i < values.size(); ++i)
        parts << QString::number(values[i], 'f', decimals);
    return parts.join(QStringLiteral(", "));
}

} // namespace spoonbot::cli
