# Writing the firmware onto the board with avrdude, and what its output means. Qt Core.
add_library(spoonbot_flash STATIC
    avrdudeoutput.h avrdudeoutput.cpp
    firmwareflasher.h firmwareflasher.cpp
)
target_link_libraries(spoonbot_flash PUBLIC spoonbot_common spoonbot_ports Qt6::Core)
set_target_properties(spoonbot_flash PROPERTIES AUTOMOC ON)
spoonbot_set_warnings(spoonbot_flash)
target_link_libraries(spoonbot_core INTERFACE spoonbot_flash)
