# Emulator (hardware-in-the-loop) tests: the real firmware .elf on simavr, driven over a
# pty by the host codec. Label `hil`; each session has its own pty, so no RUN_SERIAL.
if(NOT TARGET firmware OR NOT TARGET spoonbot-sim)
    message(STATUS "avr-gcc or simavr missing: the emulator (hil) tests are skipped")
    return()
endif()
get_property(firmware_elf GLOBAL PROPERTY SPOONBOT_FIRMWARE_ELF)

add_library(spoonbot_hilsession STATIC hilsession.cpp hilsession.h hiltestsupport.h holdlatency.h pulselog.cpp pulselog.h)
target_link_libraries(spoonbot_hilsession PUBLIC Qt6::Test Qt6::SerialPort spoonbot_protocol)
target_compile_definitions(spoonbot_hilsession PRIVATE
    SPOONBOT_SIM_PATH="$<TARGET_FILE:spoonbot-sim>"
    SPOONBOT_FIRMWARE_ELF="${firmware_elf}")
add_dependencies(spoonbot_hilsession firmware spoonbot-sim)
spoonbot_set_warnings(spoonbot_hilsession)

foreach(suite tst_hillink tst_hilmotion tst_hilsafety tst_hilpulsetiming tst_hilstop)
    spoonbot_add_qtest(NAME ${suite} SOURCES ${suite}.cpp
                       LIBS spoonbot_hilsession spoonbot_firmware_logic LABELS hil)
endforeach()

# The MPU6050 on the emulated TWI bus, against the default arm's kinematics.
spoonbot_add_qtest(NAME tst_hilimu SOURCES tst_hilimu.cpp
                   LIBS spoonbot_hilsession spoonbot_sim spoonbot_robot LABELS hil)

# spoonbot-sim as a process, for tests that bring their own serial code.
add_library(spoonbot_hilemulator STATIC emulatorprocess.cpp emulatorprocess.h pulsechanges.h)
target_link_libraries(spoonbot_hilemulator PUBLIC Qt6::Test Qt6::Core)
target_compile_definitions(spoonbot_hilemulator PUBLIC
    SPOONBOT_SIM_PATH="$<TARGET_FILE:spoonbot-sim>"
    SPOONBOT_FIRMWARE_ELF="${firmware_elf}")
add_dependencies(spoonbot_hilemulator firmware spoonbot-sim)
spoonbot_set_warnings(spoonbot_hilemulator)

# The 100-run STOP latency measurement of issue #16 (minutes; not part of ctest).
add_custom_target(hil-stop-latency
    COMMAND ${CMAKE_COMMAND} -E env SPOONBOT_HIL_RUNS=100 QT_QPA_PLATFORM=offscreen
            $<TARGET_FILE:tst_hilstop>
    DEPENDS tst_hilstop
    USES_TERMINAL)

# The robot link (core/link) end to end over the emulator's pty.
spoonbot_add_qtest(NAME tst_link_hil
                   SOURCES tst_link_hil.cpp ${PROJECT_SOURCE_DIR}/tests/core/link/faultytransport.cpp
                   LIBS spoonbot_link spoonbot_session spoonbot_kinematics spoonbot_hilemulator LABELS hil)

# Flashing with Debian's avrdude through Debian's Mega bootloader, then feeding.
find_program(SPOONBOT_AVRDUDE avrdude)
find_file(SPOONBOT_BOOTLOADER_HEX stk500boot_v2_mega2560.hex
          PATHS /usr/share/arduino/hardware/arduino/avr/bootloaders/stk500v2 NO_DEFAULT_PATH)
if(SPOONBOT_AVRDUDE AND SPOONBOT_BOOTLOADER_HEX)
    spoonbot_add_qtest(NAME tst_hilflash SOURCES tst_hilflash.cpp LIBS spoonbot_hilemulator LABELS hil)
    get_filename_component(firmware_dir "${firmware_elf}" DIRECTORY)
    target_compile_definitions(tst_hilflash PRIVATE
        SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>"
        SPOONBOT_FIRMWARE_HEX="${firmware_dir}/spoonbot-firmware.hex"
        SPOONBOT_BOOTLOADER_HEX="${SPOONBOT_BOOTLOADER_HEX}"
        SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(tst_hilflash spoonbot-cli)
else()
    message(STATUS "avrdude or the Mega bootloader (arduino-core-avr) missing: tst_hilflash is skipped")
endif()
