# spoonbot-sim: the simavr harness that runs the real firmware for the emulator tests.
# Around the MCU: the arm the servo pulses move and the MPU6050 on its spoon, on TWI.
add_executable(spoonbot-sim
    bootloader.cpp bootloader.h
    configsniffer.cpp configsniffer.h
    eventlog.cpp eventlog.h
    main.cpp
    mpu6050.cpp mpu6050.h
    ptybridge.cpp ptybridge.h
    pwmrecorder.cpp pwmrecorder.h
    spoonmotion.cpp spoonmotion.h
    twibus.cpp twibus.h
    twidevice.h
    wallclockpacer.cpp wallclockpacer.h)
target_include_directories(spoonbot-sim PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(spoonbot-sim PRIVATE PkgConfig::SIMAVR util spoonbot_sim spoonbot_robot spoonbot_protocol)
spoonbot_set_warnings(spoonbot-sim)
