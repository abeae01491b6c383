# The export schema (spoonbot.samples/1, spoonbot.metrics/1): the one writer of samples and
# metrics for the engineering screen and spoonbot-cli. Qt Core only.
add_library(spoonbot_export STATIC
    exportschema.cpp exportschema.h
    jsonrows.cpp jsonrows.h
    metricsexport.cpp metricsexport.h
    samplesexport.cpp samplesexport.h
)
add_library(spoonbot::export ALIAS spoonbot_export)
target_link_libraries(spoonbot_export PUBLIC spoonbot_compare spoonbot_storage Qt6::Core)
spoonbot_set_warnings(spoonbot_export)
target_link_libraries(spoonbot_core INTERFACE spoonbot_export)
