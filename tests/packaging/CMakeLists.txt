# Firmware flashing (fake avrdude), the installed desktop files and the Debian package.
spoonbot_add_qtest(NAME tst_firmwareflasher SOURCES tst_firmwareflasher.cpp fakeavrdude.h LIBS spoonbot_link)

spoonbot_add_qtest(NAME tst_cli_flash SOURCES tst_cli_flash.cpp fakeavrdude.h LIBS Qt6::Core LABELS cli)
target_compile_definitions(tst_cli_flash PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>")
add_dependencies(tst_cli_flash spoonbot-cli)

spoonbot_add_qtest(NAME tst_packagefiles SOURCES tst_packagefiles.cpp LIBS spoonbot_link LABELS package)
target_compile_definitions(tst_packagefiles PRIVATE SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    SPOONBOT_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                    SPOONBOT_VERSION="${PROJECT_VERSION}")

# The validators the desktop and software centres use (desktop-file-utils, appstream).
add_test(NAME package_desktop_entry
         COMMAND desktop-file-validate ${PROJECT_SOURCE_DIR}/packaging/invalid.example.spoonbot.desktop)
add_test(NAME package_metainfo
         COMMAND appstreamcli validate --no-net ${PROJECT_BINARY_DIR}/packaging/invalid.example.spoonbot.metainfo.xml)
set_tests_properties(package_desktop_entry package_metainfo PROPERTIES LABELS package)
# Builds the .deb from the built tree (ctest runs after the full build) and runs what it
# installs, the GUI included.
if(SPOONBOT_BUILD_GUI)
    add_test(NAME package_deb
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
                     ${PROJECT_HOMEPAGE_URL})
    set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 300)
endif()
