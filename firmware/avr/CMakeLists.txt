# The Arduino Mega 2560 firmware. Built as its own CMake project with cmake/AvrGcc.cmake
# (firmware/CMakeLists.txt adds it as the ExternalProject `firmware`), so the host's
# Qt and warning settings never reach avr-g++.
cmake_minimum_required(VERSION 3.25)
project(spoonbot_firmware LANGUAGES CXX)

set(SPOONBOT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "spoonbot source tree")
set(AVR_MCU atmega2560)

# The portable controller and the wire codec are the very sources the host tests run.
file(GLOB portable_sources CONFIGURE_DEPENDS
    ${SPOONBOT_SOURCE_DIR}/firmware/logic/*.cpp
    ${SPOONBOT_SOURCE_DIR}/protocol/*.cpp)

add_executable(spoonbot-firmware
    avrplatform.cpp avrplatform.h
    clock.cpp clock.h
    cxxsupport.cpp
    imu.cpp imu.h
    main.cpp
    serial.cpp serial.h
    servo.cpp servo.h servopins.h
    settings.cpp settings.h
    stopbutton.cpp stopbutton.h
    twi.cpp twi.h
    watchdog.cpp watchdog.h
    ${portable_sources})
set_target_properties(spoonbot-firmware PROPERTIES SUFFIX ".elf")
target_include_directories(spoonbot-firmware PRIVATE
    ${SPOONBOT_SOURCE_DIR}
    ${SPOONBOT_SOURCE_DIR}/firmware)
target_compile_definitions(spoonbot-firmware PRIVATE F_CPU=16000000UL)
target_compile_options(spoonbot-firmware PRIVATE
    -mmcu=${AVR_MCU} -std=gnu++14 -Os
    -ffunction-sections -fdata-sections
    -fno-exceptions -fno-rtti -fno-threadsafe-statics
    -Wall -Wextra -Wpedantic)
target_link_options(spoonbot-firmware PRIVATE -mmcu=${AVR_MCU} -Wl,--gc-sections)

add_custom_command(TARGET spoonbot-firmware POST_BUILD
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom $<TARGET_FILE:spoonbot-firmware>
            ${CMAKE_CURRENT_BINARY_DIR}/spoonbot-firmware.hex
    BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/spoonbot-firmware.hex
    COMMENT "Writing spoonbot-firmware.hex")

# Printed on every build, as GRBL does, so growth is noticed at once.
add_custom_target(firmware-size ALL
    COMMAND ${AVR_SIZE} -C --mcu=${AVR_MCU} $<TARGET_FILE:spoonbot-firmware>
    DEPENDS spoonbot-firmware
    VERBATIM)
