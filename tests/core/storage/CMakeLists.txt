# Saves that lose nothing: every saver against a full disk, a read-only directory and
# SIGKILL at random moments, each in a helper process.
add_executable(safesavehelper safesavehelper.cpp savers.h)
target_include_directories(safesavehelper PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(safesavehelper PRIVATE spoonbot_session spoonbot_export spoonbot_robot)
spoonbot_set_warnings(safesavehelper)

spoonbot_add_qtest(NAME tst_safesaves SOURCES tst_safesaves.cpp savers.h
                   LIBS spoonbot_session spoonbot_export spoonbot_robot PROPERTY)
target_compile_definitions(tst_safesaves PRIVATE SAFESAVE_HELPER="$<TARGET_FILE:safesavehelper>")
add_dependencies(tst_safesaves safesavehelper)
