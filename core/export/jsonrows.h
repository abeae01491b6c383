#pragma once
// JSON that people can read and diff: indented, but an array of plain values (a sample row,
// five joint values) stays on one line. 6 s at 100 Hz is then 601 lines, not 13000.

#include <QByteArray>
#include <QJsonObject>

namespace spoonbot {

QByteArray toJsonRows(const QJsonObject &object);

} // namespace spoonbot
