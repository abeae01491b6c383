# spoonbot-bench (only with -DSPOONBOT_BUILD_BENCHMARKS=ON): prints per-operation timings.
add_executable(spoonbot-bench
    main.cpp
    bench_trajectory.cpp bench_trajectory.h
    bench_kinematics.cpp bench_kinematics.h
    bench_cycle.cpp bench_cycle.h
)
target_link_libraries(spoonbot-bench PRIVATE spoonbot::core)
spoonbot_set_warnings(spoonbot-bench)
