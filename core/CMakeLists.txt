# spoonbot::core is the sum of small libraries, one per concern; the planning and
# kinematics ones have no Qt. Each subdirectory adds itself to spoonbot_core.
add_library(spoonbot_core INTERFACE)
add_library(spoonbot::core ALIAS spoonbot_core)
target_link_libraries(spoonbot_core INTERFACE spoonbot_protocol) # ../protocol, host and firmware

add_subdirectory(common)
add_subdirectory(storage)
add_subdirectory(robot)
add_subdirectory(kinematics)
add_subdirectory(trajectory)
add_subdirectory(cycle)
add_subdirectory(ports)
add_subdirectory(link)
add_subdirectory(sim)
add_subdirectory(flash)
add_subdirectory(session)
add_subdirectory(compare)
add_subdirectory(export)
