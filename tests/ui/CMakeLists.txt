# Widget tests (offscreen). UI-2 and UI-3 add their suites in their marked blocks.

# engineering screen (UI-2)
spoonbot_add_qtest(NAME tst_engineering SOURCES tst_engineering.cpp LIBS spoonbot::ui Qt6::Svg LABELS ui)
if(SPOONBOT_BUILD_BENCHMARKS)
    spoonbot_add_qtest(NAME tst_bench_engineering SOURCES ../bench/tst_bench_engineering.cpp LIBS spoonbot::ui LABELS bench)
endif()

# 3D view (UI-3)
spoonbot_add_qtest(NAME tst_view3d_camera SOURCES tst_view3d_camera.cpp LIBS spoonbot::ui PROPERTY)
spoonbot_add_qtest(NAME tst_view3d SOURCES tst_view3d.cpp LIBS spoonbot::ui LABELS ui)
spoonbot_add_qtest(NAME tst_view3d_playback SOURCES tst_view3d_playback.cpp LIBS spoonbot::ui LABELS ui)
