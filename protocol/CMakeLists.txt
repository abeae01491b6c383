# The wire protocol codec, shared by the host (core/link) and the firmware, so neither reaches
# into the other for it. The same portable sources (no STL, no heap) are compiled into the
# Arduino firmware by the AVR build; codename.cpp is for host logs only.
add_library(spoonbot_protocol STATIC
    PROTOCOL.md
    protocol.h codename.cpp
    bytes.h
    crc16.h crc16.cpp
    cobs.h cobs.cpp
    messages.h messages.cpp
    frameencoder.h frameencoder.cpp
    framedecoder.h framedecoder.cpp
    sequence.h sequence.cpp
    stopdetector.h stopdetector.cpp
)
target_include_directories(spoonbot_protocol PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(spoonbot_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
spoonbot_set_warnings(spoonbot_protocol)
add_library(spoonbot::protocol ALIAS spoonbot_protocol)
