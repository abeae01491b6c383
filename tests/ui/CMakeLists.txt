# Widget tests (offscreen). UI-2 and UI-3 add their suites in their marked blocks.

# main window, caregiver, teach, settings (shell)
spoonbot_add_qtest(NAME tst_mainwindow SOURCES tst_mainwindow.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_teach SOURCES tst_teach.cpp guibench.h ../core/session/sessionposes.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_settings SOURCES tst_settings.cpp LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_modelchange SOURCES tst_modelchange.cpp guibench.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_onegate SOURCES tst_onegate.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_screenwords SOURCES tst_screenwords.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_screensizes SOURCES tst_screensizes.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)

# caregiver trust: STOP anywhere, the primary action, recovery after a stop
spoonbot_add_qtest(NAME tst_stopanywhere SOURCES tst_stopanywhere.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_primaryaction SOURCES tst_primaryaction.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_recovery SOURCES tst_recovery.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_stopbuttonbar SOURCES tst_stopbuttonbar.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
# the whole meal: the meal panel
spoonbot_add_qtest(NAME tst_mealpanel SOURCES tst_mealpanel.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_mouthwait SOURCES tst_mouthwait.cpp guibench.h feedhelpers.h LIBS spoonbot::ui LABELS ui)
# The suites that load resources/poses/example-poses.json (feedhelpers.h).
foreach(suite IN ITEMS tst_mainwindow tst_screenwords tst_screensizes tst_stopanywhere tst_primaryaction tst_recovery
                      tst_onegate tst_stopbuttonbar tst_mealpanel tst_mouthwait)
    target_compile_definitions(${suite} PRIVATE SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# engineering screen (UI-2)
spoonbot_add_qtest(NAME tst_engineering SOURCES tst_engineering.cpp LIBS spoonbot::ui Qt6::Svg LABELS ui)
# the exports of the screen and of spoonbot-cli: one schema, the same numbers
spoonbot_add_qtest(NAME tst_exportroundtrip SOURCES tst_exportroundtrip.cpp LIBS spoonbot::ui LABELS ui cli)
target_compile_definitions(tst_exportroundtrip PRIVATE SPOONBOT_CLI_PATH="$<TARGET_FILE:spoonbot-cli>")
add_dependencies(tst_exportroundtrip spoonbot-cli)
if(SPOONBOT_BUILD_BENCHMARKS)
    spoonbot_add_qtest(NAME tst_bench_engineering SOURCES ../bench/tst_bench_engineering.cpp LIBS spoonbot::ui LABELS bench)
endif()

# 3D view (UI-3)
spoonbot_add_qtest(NAME tst_view3d_camera SOURCES tst_view3d_camera.cpp LIBS spoonbot::ui PROPERTY)
spoonbot_add_qtest(NAME tst_view3d SOURCES tst_view3d.cpp LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_view3d_playback SOURCES tst_view3d_playback.cpp LIBS spoonbot::ui LABELS ui)
