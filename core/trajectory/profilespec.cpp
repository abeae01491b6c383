#include "trajectory/profilespec.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <iterator>

namespace spoonbot {

namespace {

struct NamedOrder
{
    const char *name;
    int order;
};

constexpr std::array<NamedOrder, 6> kNamedOrders{{
    {"linear", 1}, {"parabolic", 2}, {"cubic", 3}, {"quintic", 5}, {"septic", 7}, {"nonic", 9},
}};

constexpr const char *kPolyPrefix = "poly:";

Error unknownProfile(const std::string &name)
{
    return Error{ErrorCode::InvalidArgument,
                 "unknown profile \"" + name
                     + "\"; expected linear, parabolic, cubic, quintic, septic, nonic, poly:N (N = 1.."
                     + std::to_string(kMaxPolynomialOrder) + "), trapezoidal (or lspb), cycloidal or scurve",
                 -1};
}

} // namespace

Result<ProfileSpec> parseProfile(const std::string &name)
{
    for (const NamedOrder &named : kNamedOrders) {
        if (name == named.name)
            return ProfileSpec{ProfileKind::Polynomial, named.order};
    }
    if (name == "trapezoidal" || name == "lspb")
        return ProfileSpec{ProfileKind::Lspb, 0};
    if (name == "cycloidal")
        return ProfileSpec{ProfileKind::Cycloidal, 0};
    if (name == "scurve")
        return ProfileSpec{ProfileKind::SCurve, 0};

    const std::string prefix = kPolyPrefix;
    if (name.compare(0, prefix.size(), prefix) != 0)
        return unknownProfile(name);
    const std::string digits = name.substr(prefix.size());
    const bool allDigits = !digits.empty() && digits.size() <= 3
        && std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!allDigits)
        return unknownProfile(name);
    const int order = std::atoi(digits.c_str());
    if (order < 1 || order > kMaxPolynomialOrder) {
        return Error{ErrorCode::InvalidArgument,
                     "polynomial order in \"" + name + "\" is " + std::to_string(order)
                         + "; must be 1.." + std::to_string(kMaxPolynomialOrder),
                     -1};
    }
    return ProfileSpec{ProfileKind::Polynomial, order};
}

std::string toString(const ProfileSpec &profile)
{
    switch (profile.kind) {
    case ProfileKind::Lspb: return "trapezoidal";
    case ProfileKind::Cycloidal: return "cycloidal";
    case ProfileKind::SCurve: return "scurve";
    case ProfileKind::Polynomial: break;
    }
    for (const NamedOrder &named : kNamedOrders) {
        if (profile.order == named.order)
            return named.name;
    }
    return kPolyPrefix + std::to_string(profile.order);
}

int startConditionCount(int order) { return order / 2 + 1; }

int endConditionCount(int order) { return (order + 1) / 2; }

std::string freeEndCondition(const ProfileSpec &profile)
{
    if (profile.kind != ProfileKind::Polynomial || profile.order % 2 != 0)
        return {};
    static constexpr const char *kDerivativeNames[] = {"position", "velocity", "acceleration", "jerk", "snap"};
    const int free = endConditionCount(profile.order); // the first derivative the end does not fix
    const std::string name = free < int(std::size(kDerivativeNames)) ? std::string(kDerivativeNames[free])
                                                                     : "derivative " + std::to_string(free);
    return "poly:" + std::to_string(profile.order) + " leaves the end " + name + " free";
}

int boundedRateCount(const ProfileSpec &profile)
{
    switch (profile.kind) {
    case ProfileKind::Lspb: return 2;
    case ProfileKind::Cycloidal:
    case ProfileKind::SCurve: return 3;
    case ProfileKind::Polynomial: break;
    }
    // Derivatives 0..h are continuous at both ends, so derivative h+1 stays finite.
    const int continuous = std::min(startConditionCount(profile.order), endConditionCount(profile.order));
    return std::min(continuous, 3);
}

} // namespace spoonbot
