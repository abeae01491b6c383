# spoonbot-cli: the command-line tool.
qt_add_executable(spoonbot-cli
    cli/main.cpp
    cli/command.h cli/commands.cpp cli/commandlist.h
    cli/options.cpp cli/options.h
    cli/robotoption.cpp cli/robotoption.h
    cli/moveoptions.cpp cli/moveoptions.h
    cli/jsonout.cpp cli/jsonout.h
    cli/plancases.cpp cli/plancases.h
    cli/cmd_fk.cpp
    cli/cmd_ik.cpp
    cli/cmd_plan.cpp
    cli/cmd_coeffs.cpp
    cli/cmd_compare.cpp
    cli/cmd_ports.cpp
    cli/cmd_run.cpp
    cli/cmd_cycle.cpp
    cli/cmd_via.cpp
    cli/cmd_flash.cpp
    cli/planout.cpp cli/planout.h
    cli/metricstext.cpp cli/metricstext.h
    cli/plotoption.cpp cli/plotoption.h
    cli/violationreport.cpp cli/violationreport.h
    cli/cycleoptions.cpp cli/cycleoptions.h
)
set_target_properties(spoonbot-cli PROPERTIES MACOSX_BUNDLE OFF)
target_compile_definitions(spoonbot-cli PRIVATE SPOONBOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(spoonbot-cli PRIVATE spoonbot::core Qt6::Core)
spoonbot_set_warnings(spoonbot-cli)
install(TARGETS spoonbot-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# --plot draws with the engineering screen's charts (ui/), so it needs the GUI's libraries.
if(SPOONBOT_BUILD_GUI)
    target_compile_definitions(spoonbot-cli PRIVATE SPOONBOT_CLI_PLOTS)
    target_link_libraries(spoonbot-cli PRIVATE spoonbot::charts)
endif()

# GUI (UI-1): the spoonbot application.
if(SPOONBOT_BUILD_GUI)
    add_subdirectory(gui)
endif()
