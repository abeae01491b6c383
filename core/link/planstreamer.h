#pragma once
// One plan on its way through the link: its gated setpoints streamed under the firmware's
// credit, START once enough are buffered, rewinds after losses, progress from STATUS and
// the summary at its end. It sends through the frame channel; the owner keeps the link's
// state and signals.

#include "link/executableplan.h"
#include "link/framechannel.h"
#include "link/setpointstream.h"
#include "protocol/messages.h"

#include <optional>
#include <string>
#include <vector>

namespace spoonbot::link {

class PlanStreamer
{
public:
    explicit PlanStreamer(FrameChannel &channel) : m_channel(channel) {}

    //! Streams `positionsDeg`, the gated samples of `plan`; `fwCrcErrors` is the firmware's
    //! count so far, for the plan's own.
    void begin(const ExecutablePlan &plan, const std::vector<JointVector> &positionsDeg, int fwCrcErrors);
    //! Setpoints still to stream or to be played.
    bool active() const { return m_active; }
    bool startSent() const { return m_startSent; }
    void abort();

    //! Sends the batches the window has credit for, then START once prefilled.
    void pump(int maxSetpointsPerFrame);
    //! The reply to a SETPOINTS frame; false when the firmware refused them for good (the
    //! owner stops the plan).
    bool onReply(proto::Code error, std::uint16_t nextSeq);
    //! A SETPOINTS frame lost its reply.
    void onLost();

    struct Played
    {
        double tS = 0.0;        //!< [s] plan time of the setpoint commanded now
        std::string phase;
        bool last = false;      //!< the plan's last setpoint
    };
    //! What a STATUS says was played; empty when it tells nothing new.
    std::optional<Played> track(const proto::Status &status, double periodS);
    //! Ends the plan after its last setpoint played; its counts since begin().
    PlanSummary finish(int fwCrcErrors);

    const ExecutablePlan &plan() const { return m_plan; }

private:
    void countResent();

    FrameChannel &m_channel;
    bool m_active = false;
    ExecutablePlan m_plan;
    SetpointStream m_stream;
    std::uint16_t m_nextPlanSeq = 0;
    bool m_startSent = false;
    bool m_wasStarved = false;
    PlanSummary m_summary;
    LinkCounters m_countersAtStart;
    int m_fwCrcErrorsAtStart = 0;
};

} // namespace spoonbot::link
