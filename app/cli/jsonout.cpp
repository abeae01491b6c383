#include "jsonout.h"

#include <QJsonDocument>
#include <QTextStream>

namespace spoonbot::cli {

void printJson(const QJsonObject &object)
{
    QTextStream(stdout) << QJsonDocument(object).toJson(QJsonDocument::Indented);
}

QString joinNumbers(const Eigen::VectorXd &values, int decimals)
{
    QStringList parts;
    for (Eigen::Index i = 0; i < values.size(); ++i)
        parts << QString::number(values[i], 'f', decimals);
    return parts.join(QStringLiteral(", "));
}

} // namespace spoonbot::cli
