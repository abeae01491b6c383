#include "plainwords.h"

#include <QCoreApplication>

namespace spoonbot {

//! The translation context of these texts: lupdate files them under the context PlainWords::tr() is
//! called in, so the class names the same context at run time.
struct PlainWords
{
    Q_DECLARE_TR_FUNCTIONS(spoonbot::PlainWords)
};

bool endsConnection(link::LinkErrorKind kind)
{
    using link::LinkErrorKind;
    switch (kind) {
    case LinkErrorKind::PlanRejected:
    case LinkErrorKind::CommandRejected:
    case LinkErrorKind::FirmwareFault:
    case LinkErrorKind::FirmwareRestarted: return false;
    default: return true;
    }
}

QString plainLinkError(const link::LinkError &error, const QString &portName)
{
    using link::LinkErrorKind;
    switch (error.kind) {
    case LinkErrorKind::PortMissing: return PlainWords::tr("No robot is plugged in at %1. Check the cable, then press Connect.").arg(portName);
    case LinkErrorKind::PortBusy: return PlainWords::tr("Another program is using %1. Close it, then press Connect.").arg(portName);
    case LinkErrorKind::PermissionDenied:
        return PlainWords::tr("This computer does not allow spoonbot to open %1. See Details.").arg(portName);
    case LinkErrorKind::NoFirmware: return PlainWords::tr("The board at %1 does not answer as a spoonbot robot.").arg(portName);
    case LinkErrorKind::VersionMismatch: return PlainWords::tr("The robot's firmware is too old or too new for this program.");
    case LinkErrorKind::ConfigRejected: return PlainWords::tr("The robot did not accept the robot configuration.");
    case LinkErrorKind::PlanRejected: return PlainWords::tr("The robot refused the move.");
    case LinkErrorKind::CommandRejected: return PlainWords::tr("The robot refused a command.");
    case LinkErrorKind::FirmwareFault: return PlainWords::tr("The robot stopped itself because of a fault.");
    case LinkErrorKind::FirmwareSilent: return PlainWords::tr("The robot stopped answering.");
    case LinkErrorKind::FirmwareRestarted: return PlainWords::tr("The robot restarted.");
    case LinkErrorKind::PortLost: return PlainWords::tr("The connection to the robot was lost. Check the cable.");
    }
    return error.message;
}

QString plainMoveError(const Error &error, const QString &hint)
{
    QString text;
    switch (error.code) {
    case ErrorCode::OutOfReach: text = PlainWords::tr("The arm can't reach further that way."); break;
    case ErrorCode::JointLimit:
        text = error.joint >= 0 ? PlainWords::tr("Joint %1 of the arm can't turn further that way.").arg(error.joint + 1)
                                : PlainWords::tr("A joint of the arm can't turn further that way.");
        break;
    case ErrorCode::Singular: text = PlainWords::tr("The arm can't move the spoon that way from this pose."); break;
    default: text = PlainWords::tr("The arm can't move there."); break;
    }
    return hint.isEmpty() ? text : PlainWords::tr("%1 %2").arg(text, hint);
}

QString plainSaveReason(const Error &error)
{
    if (error.code == ErrorCode::DiskFull)
        return PlainWords::tr("the disk is full");
    QString reason = QString::fromStdString(error.message);
    if (reason.endsWith(QLatin1Char('.')))
        reason.chop(1);
    return reason;
}

} // namespace spoonbot
