# Firmware flashing (fake avrdude), the installed desktop files and the Debian package.
spoonbot_add_qtest(NAME tst_firmwareflasher SOURCES tst_firmwareflasher.cpp fakeavrdude.h LIBS spoonbot_flash)

spoonbot_add_qtest(NAME tst_cli_flash SOURCES tst_cli_flash.cpp fakeavrdude.h LIBS Qt6::Core LABELS cli)
target_compile_definitions(tst_cli_flash PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>")
add_dependencies(tst_cli_flash spoonbot-cli)

spoonbot_add_qtest(NAME tst_packagefiles SOURCES tst_packagefiles.cpp LIBS spoonbot_ports LABELS package)
target_compile_definitions(tst_packagefiles PRIVATE SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    SPOONBOT_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                                    SPOONBOT_VERSION="${PROJECT_VERSION}"
                                                    SPOONBOT_APP_ID="${SPOONBOT_APP_ID}")

# The validators the desktop and software centres use (desktop-file-utils, appstream) and
# Debian's package checker; found here so the package check below sees their packages.
find_program(DESKTOP_FILE_VALIDATE_EXECUTABLE desktop-file-validate REQUIRED)
find_program(APPSTREAMCLI_EXECUTABLE appstreamcli REQUIRED)
find_program(LINTIAN_EXECUTABLE lintian REQUIRED)
add_test(NAME package_desktop_entry
         COMMAND ${DESKTOP_FILE_VALIDATE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/packaging/spoonbot.desktop)
add_test(NAME package_metainfo
         COMMAND ${APPSTREAMCLI_EXECUTABLE} validate --no-net ${PROJECT_BINARY_DIR}/packaging/${SPOONBOT_APP_ID}.metainfo.xml)
# The screenshots a release lists once it names their web address (none by default).
add_test(NAME package_metainfo_screenshots
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DAPP_ID=${SPOONBOT_APP_ID}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/metainfo-screenshots -DAPPSTREAMCLI=${APPSTREAMCLI_EXECUTABLE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/metainfo_screenshots.cmake)
# Every package the configure step found is installed by .ci/packages.txt without recommends.
add_test(NAME package_dependencies_listed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_packages.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/.ci/packages.txt)
set_tests_properties(package_desktop_entry package_metainfo package_metainfo_screenshots package_dependencies_listed
                     PROPERTIES LABELS package)
# Builds the .deb from the built tree (ctest runs after the full build) and runs what it
# installs, the GUI included.
if(SPOONBOT_BUILD_GUI)
    add_test(NAME package_deb
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
                     ${PROJECT_SOURCE_DIR} ${SPOONBOT_APP_ID} ${LINTIAN_EXECUTABLE})
    set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 300)
endif()
