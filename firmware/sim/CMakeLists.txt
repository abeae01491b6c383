# spoonbot-sim: the simavr harness that runs the real firmware for the emulator tests.
add_executable(spoonbot-sim
    eventlog.cpp eventlog.h
    main.cpp
    ptybridge.cpp ptybridge.h
    pwmrecorder.cpp pwmrecorder.h
    wallclockpacer.cpp wallclockpacer.h)
target_include_directories(spoonbot-sim PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(spoonbot-sim PRIVATE PkgConfig::SIMAVR util)
spoonbot_set_warnings(spoonbot-sim)
