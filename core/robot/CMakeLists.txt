# Robot configuration: the model's JSON file format, validation, the built-in default arm
# (compiled in as a Qt resource) and the store that keeps the last good model.
qt_add_resources(spoonbot_robot_resources ${PROJECT_SOURCE_DIR}/resources/robots.qrc)

add_library(spoonbot_robot STATIC
    robotmodel.h
    robotvalidation.cpp robotvalidation.h
    robotjson.cpp robotjson.h
    robotconfig.cpp robotconfig.h
    robotconfigstore.cpp robotconfigstore.h
    ${spoonbot_robot_resources}
)
add_library(spoonbot::robot ALIAS spoonbot_robot)
# protocol: the ranges CONFIG carries, so a model the firmware would refuse is refused here.
target_link_libraries(spoonbot_robot PUBLIC spoonbot_common spoonbot_storage Qt6::Core PRIVATE spoonbot_protocol)
spoonbot_set_warnings(spoonbot_robot)
target_link_libraries(spoonbot_core INTERFACE spoonbot_robot)
