# The host side of the robot link (serial port or simulated robot) and the simulated robot,
# which runs the firmware's portable controller (spoonbot_firmware_logic). Qt Core and
# SerialPort, no widgets.
add_library(spoonbot_link STATIC
    avrdudeoutput.h avrdudeoutput.cpp
    executableplan.h executableplan.cpp
    firmwareflasher.h firmwareflasher.cpp
    fixedpoint.h
    imusynth.h imusynth.cpp
    inflightwindow.h inflightwindow.cpp
    linkconstants.h
    linktypes.h linktypes.cpp
    motiongate.h motiongate.cpp
    portdiscovery.h portdiscovery.cpp
    robotlink.h robotlink.cpp robotlinkconfig.cpp robotlinkframes.cpp robotlinkstream.cpp
    serialtransport.h serialtransport.cpp
    servomodel.h servomodel.cpp
    setpointstream.h setpointstream.cpp
    simplatform.h simplatform.cpp
    simulatedrobot.h simulatedrobot.cpp
    transport.h
    transportfactory.h transportfactory.cpp
    virtualtransport.h virtualtransport.cpp
    wireconfig.h wireconfig.cpp
)
add_library(spoonbot::link ALIAS spoonbot_link)
target_link_libraries(spoonbot_link
    PUBLIC spoonbot_common spoonbot_protocol spoonbot_robot spoonbot_trajectory spoonbot_kinematics
           spoonbot_firmware_logic Qt6::Core Qt6::SerialPort)
set_target_properties(spoonbot_link PROPERTIES AUTOMOC ON)
spoonbot_set_warnings(spoonbot_link)
target_link_libraries(spoonbot_core INTERFACE spoonbot_link)
