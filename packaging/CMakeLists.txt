# Install rules for everything but the binaries (app/ installs those) and the Debian package.
# `cmake --install build --prefix /usr` or `cpack -G DEB --config build/CPackConfig.cmake`.

# udev reads rules from /usr/lib/udev/rules.d (Debian 12), not from the multiarch libdir and
# not from /usr/local: with another prefix, copy the rule to /etc/udev/rules.d.
set(SPOONBOT_UDEV_RULES_DIR "lib/udev/rules.d" CACHE STRING "udev rules directory, relative to the prefix")
set(SPOONBOT_DATA_DIR ${CMAKE_INSTALL_DATADIR}/spoonbot)
# Date of the release PROJECT_VERSION names (AppStream); set with the version.
set(SPOONBOT_RELEASE_DATE 2026-12-13)

# --- Robot data and firmware (share/spoonbot/) ---
install(FILES ${PROJECT_SOURCE_DIR}/resources/robots/parikh-5dof.json DESTINATION ${SPOONBOT_DATA_DIR}/robots)
install(FILES ${PROJECT_SOURCE_DIR}/resources/poses/example-poses.json DESTINATION ${SPOONBOT_DATA_DIR}/poses)
if(TARGET firmware)
    include(ExternalProject)
    ExternalProject_Get_Property(firmware BINARY_DIR)
    install(FILES ${BINARY_DIR}/spoonbot-firmware.hex DESTINATION ${SPOONBOT_DATA_DIR}/firmware)
else()
    message(STATUS "no firmware target: the package will not contain the firmware .hex")
endif()

# --- Desktop integration ---
install(FILES 70-spoonbot.rules DESTINATION ${SPOONBOT_UDEV_RULES_DIR})
install(FILES spoonbot.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications RENAME ${SPOONBOT_APP_ID}.desktop)
# AppStream wants web addresses for screenshots. The project has no web site yet, so the
# README's screenshots are listed only when a release build says where resources/screenshots/
# is published (e.g. -DSPOONBOT_SCREENSHOT_BASE_URL=https://…/resources/screenshots).
set(SPOONBOT_SCREENSHOT_BASE_URL "" CACHE STRING "https address of resources/screenshots/ for the AppStream entry; empty: none")
include(${CMAKE_CURRENT_SOURCE_DIR}/metainfoscreenshots.cmake)
spoonbot_metainfo_screenshots("${SPOONBOT_SCREENSHOT_BASE_URL}" SPOONBOT_METAINFO_SCREENSHOTS)
configure_file(spoonbot.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/${SPOONBOT_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${SPOONBOT_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# --- Licence and Debian documentation (share/doc/spoonbot/) ---
set(SPOONBOT_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/spoonbot)
install(FILES debian/copyright DESTINATION ${SPOONBOT_DOC_DIR})
find_program(GZIP_EXECUTABLE gzip REQUIRED)
set(spoonbot_changelog_gz ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz)
# -n: no name or time stamp inside, so the package is reproducible.
add_custom_command(OUTPUT ${spoonbot_changelog_gz}
    COMMAND ${GZIP_EXECUTABLE} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${spoonbot_changelog_gz}
    DEPENDS debian/changelog
    COMMENT "Compressing the Debian changelog"
    VERBATIM)
add_custom_target(spoonbot-changelog ALL DEPENDS ${spoonbot_changelog_gz})
install(FILES ${spoonbot_changelog_gz} DESTINATION ${SPOONBOT_DOC_DIR})
include(${CMAKE_CURRENT_SOURCE_DIR}/manpages.cmake)

# The app icon: the SVG as drawn, plus PNG sizes rendered at build time with QSvgRenderer.
set(SPOONBOT_ICON_SVG ${PROJECT_SOURCE_DIR}/resources/icons/spoonbot.svg)
set(SPOONBOT_ICON_DIR ${CMAKE_INSTALL_DATADIR}/icons/hicolor)
install(FILES ${SPOONBOT_ICON_SVG} DESTINATION ${SPOONBOT_ICON_DIR}/scalable/apps)
if(SPOONBOT_BUILD_GUI)
    qt_add_executable(spoonbot-svgtopng svgtopng.cpp)
    set_target_properties(spoonbot-svgtopng PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(spoonbot-svgtopng PRIVATE Qt6::Gui Qt6::Svg)
    spoonbot_set_warnings(spoonbot-svgtopng)
    set(spoonbot_icon_pngs)
    foreach(size 48 64 128 256)
        set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/spoonbot.png)
        add_custom_command(OUTPUT ${png}
            COMMAND spoonbot-svgtopng ${SPOONBOT_ICON_SVG} ${png} ${size}
            DEPENDS spoonbot-svgtopng ${SPOONBOT_ICON_SVG}
            COMMENT "Rendering the ${size}x${size} app icon"
            VERBATIM)
        install(FILES ${png} DESTINATION ${SPOONBOT_ICON_DIR}/${size}x${size}/apps)
        list(APPEND spoonbot_icon_pngs ${png})
    endforeach()
    add_custom_target(spoonbot-icons ALL DEPENDS ${spoonbot_icon_pngs})
endif()

# --- Translations ---
# `cmake --build build --target update_translations` runs lupdate over the widgets and the
# GUI's main() into resources/translations/ (a translator opens the .ts in Qt Linguist); the
# build compiles them with lrelease and installs the .qm files in share/spoonbot/translations.
find_package(Qt6 6.4 QUIET COMPONENTS LinguistTools)
if(SPOONBOT_BUILD_GUI AND TARGET Qt6::lupdate)
    set(SPOONBOT_TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/spoonbot_de.ts)
    # The widgets (and their charts), the session layer whose phase names, Feed-blocked reasons and profile
    # errors the caregiver reads, and the link's port names.
    set(spoonbot_tr_sources ${PROJECT_SOURCE_DIR}/app/gui/main.cpp)
    foreach(target IN ITEMS spoonbot_ui spoonbot_charts spoonbot_session spoonbot_link)
        get_target_property(target_dir ${target} SOURCE_DIR)
        get_target_property(target_sources ${target} SOURCES)
        foreach(source IN LISTS target_sources)
            cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${target_dir})
            list(APPEND spoonbot_tr_sources ${source})
        endforeach()
    endforeach()
    get_target_property(spoonbot_ui_dir spoonbot_ui SOURCE_DIR)
    # Only our own headers: lupdate needs Q_OBJECT and tr(), not Qt's or Eigen's.
    qt_add_lupdate(spoonbot_ui TS_FILES ${SPOONBOT_TS_FILES} SOURCES ${spoonbot_tr_sources}
                   INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/core ${spoonbot_ui_dir}
                   OPTIONS -no-obsolete -locations relative)
    qt_add_lrelease(spoonbot_ui TS_FILES ${SPOONBOT_TS_FILES} QM_FILES_OUTPUT_VARIABLE spoonbot_qm_files
                    NO_TARGET_DEPENDENCY)
    add_custom_target(spoonbot-translations ALL DEPENDS spoonbot_ui_lrelease)
    install(FILES ${spoonbot_qm_files} DESTINATION ${SPOONBOT_DATA_DIR}/translations)
else()
    message(STATUS "Qt6LinguistTools (qt6-tools-dev) not found: no translation catalogue targets")
endif()

# --- Debian package (CPack DEB) ---
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME spoonbot)
set(CPACK_PACKAGE_VENDOR "The spoonbot developers")
set(CPACK_PACKAGE_CONTACT "The spoonbot developers <spoonbot@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "drive a spoon-feeding robot arm and plan its trajectories")
# One string (a CMake list would put ';' into the control file), lines under 80 columns.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/debian/description CPACK_PACKAGE_DESCRIPTION)
string(STRIP "${CPACK_PACKAGE_DESCRIPTION}" CPACK_PACKAGE_DESCRIPTION)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION electronics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The libraries come from shlibdeps (exact versions, each once); named here is only what the
# program loads at run time without linking it: the X11 and Wayland platform plugins (the
# SVG icon plugins come with libqt6svg6, which shlibdeps finds).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS avrdude)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/postinst)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
