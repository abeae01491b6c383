# Widget-free logic of the engineering screen: plan several profiles, measure them, compare
# measured telemetry with the plan (export/ writes them out). Qt Core only; the math is in
# trajectory/ and cycle/.
add_library(spoonbot_compare STATIC
    comparisoncurve.h
    comparisoninput.cpp comparisoninput.h
    comparisonmodel.cpp comparisonmodel.h
    comparisonplanner.cpp comparisonplanner.h
    curvemeasure.cpp curvemeasure.h
    measuredsample.h
    tipmotion.cpp tipmotion.h
    trackingsummary.cpp trackingsummary.h
)
add_library(spoonbot::compare ALIAS spoonbot_compare)
target_link_libraries(spoonbot_compare PUBLIC spoonbot_common spoonbot_trajectory spoonbot_cycle Qt6::Core)
spoonbot_set_warnings(spoonbot_compare)
target_link_libraries(spoonbot_core INTERFACE spoonbot_compare)
