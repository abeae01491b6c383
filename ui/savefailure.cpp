#include "savefailure.h"

#include <QCoreApplication>

namespace spoonbot {

QString plainSaveReason(const Error &error)
{
    if (error.code == ErrorCode::DiskFull)
        return QCoreApplication::translate("spoonbot::SaveFailure", "the disk is full");
    QString reason = QString::fromStdString(error.message);
    if (reason.endsWith(QLatin1Char('.')))
        reason.chop(1);
    return reason;
}

} // namespace spoonbot
