# Tests that run the built command-line tool.
spoonbot_add_qtest(NAME tst_cli SOURCES tst_cli.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(tst_cli PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>"
                                           SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_cli spoonbot-cli)
spoonbot_add_qtest(NAME tst_cli_cycle SOURCES tst_cli_cycle.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(tst_cli_cycle PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>"
                                                 SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_cli_cycle spoonbot-cli)
spoonbot_add_qtest(NAME tst_cli_formats SOURCES tst_cli_formats.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(tst_cli_formats PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>"
                                                   SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_cli_formats spoonbot-cli)
spoonbot_add_qtest(NAME tst_cli_plancases SOURCES tst_cli_plancases.cpp LIBS Qt6::Core spoonbot_trajectory LABELS cli)
target_compile_definitions(tst_cli_plancases PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>"
                                                     SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_cli_plancases spoonbot-cli)
# The README's examples and its Table VII table, run against the built tool.
spoonbot_add_qtest(NAME tst_readme SOURCES tst_readme.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(tst_readme PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>"
                                              SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_readme spoonbot-cli)
if(SPOONBOT_BUILD_GUI)
    # --plot draws with the GUI's charts; the test reads the pictures with Qt Gui.
    spoonbot_add_qtest(NAME tst_cli_plot SOURCES tst_cli_plot.cpp LIBS Qt6::Gui LABELS cli)
    target_compile_definitions(tst_cli_plot PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>"
                                                    SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(tst_cli_plot spoonbot-cli)
endif()
