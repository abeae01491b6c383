#pragma once
// A user profile taught on the default arm (home (90, 90, 0, 0, -90) deg): a bowl in front
// and low, the mouth higher and farther out. Used by the session and the GUI tests.

#include "session/userprofile.h"

namespace spoonbot::test {

inline session::UserProfile taughtProfile(const QString &name = QStringLiteral("Anna"))
{
    session::UserProfile p;
    p.name = name;
    p.homeDeg = (JointVector() << 90.0, 90.0, 0.0, 0.0, -90.0).finished();
    p.bowls[0].above.jointsDeg = (JointVector() << 60.0, 60.0, 40.0, 20.0, -120.0).finished();
    p.bowls[1].above.jointsDeg = (JointVector() << 120.0, 60.0, 40.0, 20.0, -120.0).finished();
    p.mouthDeg = (JointVector() << 90.0, 30.0, 30.0, 30.0, -90.0).finished();
    return p;
}

} // namespace spoonbot::test
