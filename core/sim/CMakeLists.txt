# The simulated robot: the firmware's own portable controller (spoonbot_firmware_logic) on a
# host board, lagging servos and a synthesized IMU, behind a virtual UART; and the transport
# factory that offers it as the port "sim". Qt Core, no widgets.
add_library(spoonbot_sim STATIC
    imusynth.h imusynth.cpp
    servomodel.h servomodel.cpp
    simplatform.h simplatform.cpp
    simulatedrobot.h simulatedrobot.cpp
    transportfactory.h transportfactory.cpp
    virtualtransport.h virtualtransport.cpp
)
target_link_libraries(spoonbot_sim
    PUBLIC spoonbot_link spoonbot_kinematics spoonbot_firmware_logic Qt6::Core)
set_target_properties(spoonbot_sim PROPERTIES AUTOMOC ON)
spoonbot_set_warnings(spoonbot_sim)
target_link_libraries(spoonbot_core INTERFACE spoonbot_sim)
