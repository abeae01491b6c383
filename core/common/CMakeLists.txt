add_library(spoonbot_common STATIC
    error.cpp error.h
    goldensection.h
    gravity.h
    numberformat.cpp numberformat.h
    quantity.cpp quantity.h
    peak.h
    polynomial.h
    types.h
)
target_include_directories(spoonbot_common PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(spoonbot_common PUBLIC spoonbot_protocol Eigen3::Eigen) # kJointCount
set_target_properties(spoonbot_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
spoonbot_set_warnings(spoonbot_common)
target_link_libraries(spoonbot_core INTERFACE spoonbot_common)
