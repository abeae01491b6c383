# Saving files so that nothing is lost: atomic replace with every step checked, and the
# cleaning of the temp files a killed save leaves. Qt Core; above common/, below every
# library that saves a file.
add_library(spoonbot_storage STATIC
    atomicfile.cpp atomicfile.h
)
add_library(spoonbot::storage ALIAS spoonbot_storage)
target_link_libraries(spoonbot_storage PUBLIC spoonbot_common Qt6::Core)
spoonbot_set_warnings(spoonbot_storage)
target_link_libraries(spoonbot_core INTERFACE spoonbot_storage)
