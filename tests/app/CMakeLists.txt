# Tests that run the built command-line tool.
spoonbot_add_qtest(NAME tst_cli SOURCES tst_cli.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(tst_cli PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>")
add_dependencies(tst_cli spoonbot-cli)
