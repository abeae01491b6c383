# The host side of the robot link: a Transport (serial port or the simulated robot), the
# frame channel, the handshake and CONFIG, the one motion gate and the plan streamer
# under the RobotLink façade. Qt Core and SerialPort, no widgets.
add_library(spoonbot_link STATIC
    commandgoal.h commandgoal.cpp
    executableplan.h executableplan.cpp
    fixedpoint.h
    framechannel.h framechannel.cpp
    handshake.h handshake.cpp
    inflightwindow.h inflightwindow.cpp
    linkconstants.h
    linktypes.h linktypes.cpp
    motiongate.h motiongate.cpp
    planstreamer.h planstreamer.cpp
    robotlink.h robotlink.cpp robotlinkframes.cpp
    serialtransport.h serialtransport.cpp
    setpointstream.h setpointstream.cpp
    statustelemetry.h statustelemetry.cpp
    transport.h
    wireconfig.h wireconfig.cpp
)
add_library(spoonbot::link ALIAS spoonbot_link)
target_link_libraries(spoonbot_link
    PUBLIC spoonbot_common spoonbot_protocol spoonbot_robot spoonbot_trajectory spoonbot_ports
           Qt6::Core Qt6::SerialPort)
set_target_properties(spoonbot_link PROPERTIES AUTOMOC ON)
spoonbot_set_warnings(spoonbot_link)
target_link_libraries(spoonbot_core INTERFACE spoonbot_link)
