#pragma once
// The one error convention of the core: a code, the joint it concerns (if any) and a
// message that names the quantity, the value and the unit.

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace spoonbot {

enum class ErrorCode {
    Ok = 0,
    InvalidArgument,   //!< NaN, wrong count, non-positive duration, unknown name...
    JointLimit,        //!< a position, velocity, acceleration or jerk exceeds a joint limit
    OutOfReach,        //!< a Cartesian target is farther than the arm reaches
    Singular,          //!< the target is at or too near a singular configuration
    Infeasible,        //!< the request cannot be met (order vs. boundary conditions...)
    ConfigInvalid,     //!< a robot configuration field is bad
    Io,                //!< a file could not be read or written
    DiskFull,          //!< a file could not be written: no space left, or the file-size limit
};

//! Stable lowercase name of a code, e.g. "joint_limit" (used in JSON and logs). Not called
//! toString: QTest would find it by ADL in QCOMPARE and delete[] the static string.
const char *errorCodeName(ErrorCode code);

struct Error
{
    ErrorCode code = ErrorCode::Ok;
    std::string message; //!< human-readable, names field, value and unit
    int joint = -1;      //!< 0-based joint index the error concerns, -1 for none

    //! "joint_limit: velocity of joint 3 is 520 deg/s; limit is 461 deg/s"
    std::string toString() const;
};

//! A value or an Error, never both (C++17 has no std::expected).
template <typename T>
class Result
{
public:
    Result(T value) : m_value(std::move(value)) {}
    Result(Error error) : m_error(std::move(error)) { assert(m_error.code != ErrorCode::Ok); }

    bool ok() const { return m_value.has_value(); }
    explicit operator bool() const { return ok(); }
    const T &value() const & { assert(ok()); return *m_value; }
    T &value() & { assert(ok()); return *m_value; }
    T &&value() && { assert(ok()); return std::move(*m_value); }
    const T &operator*() const & { return value(); }
    const T *operator->() const { return &value(); }
    const Error &error() const { return m_error; }

private:
    std::optional<T> m_value;
    Error m_error;
};

//! The value of an operation that returns nothing but may fail.
struct Done {};
//! Result of an operation that returns nothing but may fail: `return Done{};` on success.
using VoidResult = Result<Done>;

} // namespace spoonbot
