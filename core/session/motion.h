#pragma once
// The handle of one motion the session runs (a feeding plan, a teach move, a plan from the
// Engineering screen or the command line): how far it is, where it ends, and how it ended —
// with the reason when it did not get there. Whoever started the motion keeps it; the session
// alone updates it.

#include "common/types.h"

#include <QObject>
#include <QString>

namespace spoonbot::session {

class Motion : public QObject
{
    Q_OBJECT

public:
    enum class Outcome { Running, Reached, Stopped, Failed };
    Q_ENUM(Outcome)

    Motion(double durationS, const JointVector &endDeg) : m_durationS(durationS), m_endDeg(endDeg) {}

    double durationS() const { return m_durationS; } //!< [s]
    //! [deg] where the arm holds when the motion is Reached.
    const JointVector &endDeg() const { return m_endDeg; }
    //! [0, 1] of the duration the firmware has played.
    double fraction() const { return m_fraction; }
    Outcome outcome() const { return m_outcome; }
    //! Why it was Stopped or Failed, in the link's words; empty otherwise.
    const QString &reason() const { return m_reason; }

    //! The session's updates; a motion that has ended ignores them.
    void setPlayedS(double executedS);
    void end(Outcome outcome, const QString &reason = {});

signals:
    void progressed(double fraction);
    void ended(spoonbot::session::Motion::Outcome outcome);

private:
    double m_durationS = 0.0;
    JointVector m_endDeg = JointVector::Zero();
    double m_fraction = 0.0;
    Outcome m_outcome = Outcome::Running;
    QString m_reason;
};

} // namespace spoonbot::session
