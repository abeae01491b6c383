#include "common/error.h"

namespace spoonbot {

const char *errorCodeName(ErrorCode code)
{
    switch (code) {
    case ErrorCode::Ok: return "ok";
    case ErrorCode::InvalidArgument: return "invalid_argument";
    case ErrorCode::JointLimit: return "joint_limit";
    case ErrorCode::OutOfReach: return "out_of_reach";
    case ErrorCode::Singular: return "singular";
    case ErrorCode::Infeasible: return "infeasible";
    case ErrorCode::ConfigInvalid: return "config_invalid";
    case ErrorCode::Io: return "io";
    case ErrorCode::DiskFull: return "disk_full";
    }
    return "unknown";
}

std::string Error::toString() const
{
    return std::string(errorCodeName(code)) + ": " + message;
}

} // namespace spoonbot
