#pragma once
// The link's handshake (PROTOCOL.md "Connecting"): HELLO and its version check, then the
// robot model on the wire — CONFIG for every joint at connection, and again whenever the
// model changes, once the firmware is idle (it refuses CONFIG while it moves). It sends
// through the frame channel and tells its owner what came of each frame; the owner keeps
// the link's state and signals.

#include "common/error.h"
#include "link/framechannel.h"
#include "robot/robotmodel.h"

#include <QString>

namespace spoonbot::link {

class Handshake
{
public:
    explicit Handshake(FrameChannel &channel) : m_channel(channel) {}

    //! Takes `model` if every joint fits the wire; else the first joint's reason. A change
    //! after HELLO is due on the wire (reconfigureDue()).
    VoidResult acceptModel(const RobotModel &model);
    const RobotModel &model() const { return m_model; }

    //! A port was just opened: nothing heard yet.
    void begin(const QString &portName, const QString &displayName, qint64 openedMs);
    const LinkInfo &info() const { return m_info; }
    bool helloSeen() const { return m_helloSeen; }

    enum class Hello {
        Ignored,      //!< malformed, or the answer to a repeated request
        Configuring,  //!< first HELLO: STOP, CLEAR and every CONFIG sent
        Restarted,    //!< unsolicited HELLO: the board restarted; configuring again
        Mismatch,     //!< protocol version or joint count differ: message() says how
    };
    Hello onHello(const proto::Frame &frame, std::vector<InFlightFrame> &lost);
    //! Before HELLO: asks for it on schedule. False once kHelloTimeoutMs passed without one.
    bool waitForHello(qint64 nowMs);

    bool reconfigureDue() const { return m_configPending; }
    //! Sends the changed model's CONFIGs (the owner has the link Connecting).
    void reconfigure();

    enum class ConfigAck { Pending, Connected, Reconfigured };
    //! A CONFIG_ACK while `connecting`; Connected or Reconfigured once every joint acked.
    ConfigAck onConfigAck(const proto::Frame &frame, bool connecting, std::vector<InFlightFrame> &lost);
    //! A CONFIG lost its reply: resent while `connecting` and attempts remain, else false.
    bool resendConfig(const InFlightFrame &frame, bool connecting);

    //! The handshake's CONFIG was refused STOPPED: the STOP button on the robot is pressed
    //! (its CLEAR was refused too). It waits until STATUS says the button is released.
    void hold() { m_held = true; }
    bool held() const { return m_held; }
    //! The button was released: STOP, CLEAR and every CONFIG again.
    void retryAfterHold();

    //! Why the last HELLO was a Mismatch, or why waitForHello gave up.
    const QString &message() const { return m_message; }

private:
    void sendConfig(int joint, int attempt);
    void sendAllConfigs();
    //! A known state whatever the board was doing: hold, flush, IDLE; then the calibration.
    void sendHandshake();

    FrameChannel &m_channel;
    RobotModel m_model;
    LinkInfo m_info;
    QString m_message;
    qint64 m_openedMs = 0;        //!< [ms]
    int m_helloRequests = 0;
    bool m_helloSeen = false;
    bool m_held = false;          //!< waiting for the robot's STOP button to be released
    std::uint8_t m_configAckedMask = 0;
    bool m_configPending = false; //!< the model changed since the firmware's last CONFIG
    bool m_reconfiguring = false; //!< the CONFIGs in flight are a model change, not a connection
};

} // namespace spoonbot::link
