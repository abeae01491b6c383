# Widget-free logic of the engineering screen: plan several profiles, measure them, export
# the samples, compare measured telemetry with the plan. Qt Core only; the math is in
# trajectory/ and cycle/.
add_library(spoonbot_compare STATIC
    comparisoncurve.cpp comparisoncurve.h
    comparisoninput.cpp comparisoninput.h
    comparisonmodel.cpp comparisonmodel.h
    comparisonplanner.cpp comparisonplanner.h
    curveexport.cpp curveexport.h
    measuredsample.h
    tipmotion.cpp tipmotion.h
    trackingsummary.cpp trackingsummary.h
)
add_library(spoonbot::compare ALIAS spoonbot_compare)
target_link_libraries(spoonbot_compare PUBLIC spoonbot_common spoonbot_storage spoonbot_trajectory spoonbot_cycle Qt6::Core)
spoonbot_set_warnings(spoonbot_compare)
target_link_libraries(spoonbot_core INTERFACE spoonbot_compare)
