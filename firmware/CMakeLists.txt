# --- Portable controller logic (firmware/logic): a host library, always built ---
add_subdirectory(logic)

# --- AVR board firmware and its simavr harness (firmware/avr, firmware/sim) ---
if(NOT SPOONBOT_BUILD_FIRMWARE)
    message(STATUS "SPOONBOT_BUILD_FIRMWARE is OFF: the AVR firmware and its emulator tests are skipped")
    return()
endif()
find_program(SPOONBOT_AVR_GXX avr-g++)
find_program(SPOONBOT_AVR_OBJCOPY avr-objcopy)
find_program(SPOONBOT_AVR_SIZE avr-size)
if(SPOONBOT_AVR_GXX AND SPOONBOT_AVR_OBJCOPY AND SPOONBOT_AVR_SIZE)
    include(ExternalProject)
    set(SPOONBOT_FIRMWARE_DIR ${CMAKE_CURRENT_BINARY_DIR}/avr)
    ExternalProject_Add(firmware
        SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/avr
        BINARY_DIR ${SPOONBOT_FIRMWARE_DIR}
        CMAKE_GENERATOR ${CMAKE_GENERATOR}
        CMAKE_ARGS
            -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/AvrGcc.cmake
            -DSPOONBOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
        BUILD_ALWAYS ON
        USES_TERMINAL_BUILD ON
        INSTALL_COMMAND ""
        BUILD_BYPRODUCTS ${SPOONBOT_FIRMWARE_DIR}/spoonbot-firmware.elf
                         ${SPOONBOT_FIRMWARE_DIR}/spoonbot-firmware.hex)
    set_property(GLOBAL PROPERTY SPOONBOT_FIRMWARE_ELF ${SPOONBOT_FIRMWARE_DIR}/spoonbot-firmware.elf)
else()
    message(STATUS "avr-g++/avr-objcopy/avr-size not found: the firmware and its emulator tests are skipped")
endif()

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(SIMAVR IMPORTED_TARGET simavr simavrparts libelf)
endif()
if(SIMAVR_FOUND)
    add_subdirectory(sim)
else()
    message(STATUS "simavr (libsimavr-dev, libelf-dev) not found: the emulator harness and tests are skipped")
endif()
