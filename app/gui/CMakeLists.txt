# spoonbot: the Qt Widgets application (UI-1). The README runs ./build/app/spoonbot.
qt_add_resources(spoonbot_gui_resources ${PROJECT_SOURCE_DIR}/resources/ui.qrc)
qt_add_executable(spoonbot main.cpp ${spoonbot_gui_resources})
set_target_properties(spoonbot PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app
    MACOSX_BUNDLE OFF
    WIN32_EXECUTABLE ON)
target_compile_definitions(spoonbot PRIVATE SPOONBOT_VERSION="${PROJECT_VERSION}"
    SPOONBOT_APP_ID="${SPOONBOT_APP_ID}"
    SPOONBOT_TRANSLATIONS_RELATIVE="../${CMAKE_INSTALL_DATADIR}/spoonbot/translations")
target_link_libraries(spoonbot PRIVATE spoonbot::ui)
spoonbot_set_warnings(spoonbot)
install(TARGETS spoonbot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
