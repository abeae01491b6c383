set(SPOONBOT_PROPERTY_CASES 200 CACHE STRING "Random cases per seeded property test")

# spoonbot_add_qtest(NAME <name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>]
#                    [PROPERTY])
# PROPERTY passes --cases ${SPOONBOT_PROPERTY_CASES} to the suite.
function(spoonbot_add_qtest)
    cmake_parse_arguments(T "PROPERTY" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${T_NAME} ${T_SOURCES})
    target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(${T_NAME} PRIVATE Qt6::Test ${T_LIBS})
    spoonbot_set_warnings(${T_NAME})
    set(args)
    if(T_PROPERTY)
        set(args --cases ${SPOONBOT_PROPERTY_CASES})
    endif()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${args})
    if(NOT T_LABELS)
        set(T_LABELS unit)
    endif()
    set_tests_properties(${T_NAME} PROPERTIES
        LABELS "${T_LABELS}"
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
        TIMEOUT 600)
endfunction()

add_subdirectory(protocol)
add_subdirectory(core)
if(TARGET spoonbot_firmware_logic)
    add_subdirectory(firmware)
endif()
add_subdirectory(fuzz)
add_subdirectory(app)
add_subdirectory(hil)
add_subdirectory(packaging)
if(SPOONBOT_BUILD_GUI)
    add_subdirectory(ui)
endif()
if(SPOONBOT_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()

# Mutation testing (tests/mutation/README.md): an hour or more, so neither in `all` nor a
# ctest test; `cmake --build build --target mutation` runs every mutant of the list.
add_custom_target(mutation
    COMMAND ${PROJECT_SOURCE_DIR}/tests/mutation/run.sh --work ${CMAKE_BINARY_DIR}/mutation
    USES_TERMINAL VERBATIM)
