# spoonbot-bench (only with -DSPOONBOT_BUILD_BENCHMARKS=ON): prints per-operation timings.
add_executable(spoonbot-bench
    main.cpp
    bench_trajectory.cpp bench_trajectory.h
    bench_otg.cpp bench_otg.h
    bench_kinematics.cpp bench_kinematics.h
    bench_cycle.cpp bench_cycle.h
)
target_link_libraries(spoonbot-bench PRIVATE spoonbot::core)
spoonbot_set_warnings(spoonbot-bench)
target_compile_definitions(spoonbot-bench PRIVATE
    SPOONBOT_OTG_REFERENCE_CSV="${PROJECT_SOURCE_DIR}/tests/data/ruckig-5dof-durations.csv")
if(SPOONBOT_BUILD_GUI)
    target_sources(spoonbot-bench PRIVATE bench_view3d.cpp bench_view3d.h)
    target_link_libraries(spoonbot-bench PRIVATE spoonbot::ui)
    target_compile_definitions(spoonbot-bench PRIVATE SPOONBOT_BENCH_GUI)
endif()
