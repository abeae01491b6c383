#include "pulselog.h"

#include <QFile>

namespace spoonbot::test {

QList<Pulse> readPulseLog(const QString &path)
{
    QList<Pulse> pulses;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return pulses;
    file.readLine(); // header
    while (!file.atEnd()) {
        const QList<QByteArray> fields = file.readLine().trimmed().split(',');
        if (fields.size() == 3) // a line the harness is still writing has fewer
            pulses.append({fields[0].toULongLong(), fields[1].toInt(), fields[2].toULongLong()});
    }
    return pulses;
}

} // namespace spoonbot::test
