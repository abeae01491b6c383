# Emulator (hardware-in-the-loop) tests: the real firmware .elf on simavr, driven over a
# pty by the host codec. Label `hil`; each session has its own pty, so no RUN_SERIAL.
if(NOT TARGET firmware OR NOT TARGET spoonbot-sim)
    message(STATUS "avr-gcc or simavr missing: the emulator (hil) tests are skipped")
    return()
endif()
get_property(firmware_elf GLOBAL PROPERTY SPOONBOT_FIRMWARE_ELF)

add_library(spoonbot_hilsession STATIC hilsession.cpp hilsession.h hiltestsupport.h holdlatency.h)
target_link_libraries(spoonbot_hilsession PUBLIC Qt6::Test Qt6::SerialPort spoonbot_protocol)
target_compile_definitions(spoonbot_hilsession PRIVATE
    SPOONBOT_SIM_PATH="$<TARGET_FILE:spoonbot-sim>"
    SPOONBOT_FIRMWARE_ELF="${firmware_elf}")
add_dependencies(spoonbot_hilsession firmware spoonbot-sim)
spoonbot_set_warnings(spoonbot_hilsession)

foreach(suite tst_hillink tst_hilmotion tst_hilsafety tst_hilstop)
    spoonbot_add_qtest(NAME ${suite} SOURCES ${suite}.cpp
                       LIBS spoonbot_hilsession spoonbot_firmware_logic LABELS hil)
endforeach()

# The 100-run STOP latency measurement of issue #16 (minutes; not part of ctest).
add_custom_target(hil-stop-latency
    COMMAND ${CMAKE_COMMAND} -E env SPOONBOT_HIL_RUNS=100 QT_QPA_PLATFORM=offscreen
            $<TARGET_FILE:tst_hilstop>
    DEPENDS tst_hilstop
    USES_TERMINAL)

# The robot link (core/link) end to end over the emulator's pty.
spoonbot_add_qtest(NAME tst_link_hil
                   SOURCES tst_link_hil.cpp ${PROJECT_SOURCE_DIR}/tests/core/link/faultytransport.cpp
                   LIBS spoonbot_link LABELS hil)
target_compile_definitions(tst_link_hil PRIVATE
    SPOONBOT_SIM_PATH="$<TARGET_FILE:spoonbot-sim>"
    SPOONBOT_FIRMWARE_ELF="${firmware_elf}")
add_dependencies(tst_link_hil firmware spoonbot-sim)
