# The portable controller as a host library: the same sources the AVR build compiles
# (firmware/avr globs them), run here by the tests and the host's simulated robot.
add_library(spoonbot_firmware_logic STATIC
    platform.h
    controller.h controller.cpp hostcommands.cpp
    player.h player.cpp
    safety.h safety.cpp
    servo.h servo.cpp
    settings.h settings.cpp
)
target_include_directories(spoonbot_firmware_logic PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(spoonbot_firmware_logic PUBLIC spoonbot_protocol)
set_target_properties(spoonbot_firmware_logic PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
spoonbot_set_warnings(spoonbot_firmware_logic)
add_library(spoonbot::firmware_logic ALIAS spoonbot_firmware_logic)
