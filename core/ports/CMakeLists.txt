# Which serial ports there are, which look like an Arduino, and the simulated robot's name.
add_library(spoonbot_ports STATIC
    portdiscovery.h portdiscovery.cpp
)
target_link_libraries(spoonbot_ports PUBLIC spoonbot_common Qt6::Core Qt6::SerialPort)
spoonbot_set_warnings(spoonbot_ports)
target_link_libraries(spoonbot_core INTERFACE spoonbot_ports)
