# libFuzzer targets, built with clang++ (the host build may be gcc), each with a bounded
# CTest run (label `fuzz`) over a seed corpus written by a host-built seeder:
# - framedecoder: arbitrary bytes into the frame decoder (the codec);
# - controller: programs of frames, bytes and time into the portable controller
#   (firmware/logic) with the protocol's rules checked after every step. `fuzz-long`
#   runs it for SPOONBOT_FUZZ_LONG_RUNS executions (not a test; prints coverage).
# The fuzzers are part of `all` only with -DSPOONBOT_BUILD_FUZZERS=ON; otherwise the tests
# build them on demand through a fixture.
find_program(SPOONBOT_CLANGXX NAMES clang++ clang++-14)
if(NOT SPOONBOT_CLANGXX)
    message(STATUS "clang++ not found: the libFuzzer tests are skipped")
    return()
endif()

set(SPOONBOT_FUZZ_RUNS 200000 CACHE STRING "Executions of the bounded decoder fuzz test")
set(SPOONBOT_FUZZ_CONTROLLER_RUNS 20000 CACHE STRING "Executions of the bounded controller fuzz test")
set(SPOONBOT_FUZZ_LONG_RUNS 10000000 CACHE STRING "Executions of the fuzz-long target")

# Every header a fuzzer may include, so that editing one rebuilds it.
file(GLOB fuzz_headers CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/protocol/*.h ${PROJECT_SOURCE_DIR}/firmware/logic/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${PROJECT_SOURCE_DIR}/tests/firmware/logic/fakeplatform.h)

# spoonbot_add_fuzzer(NAME <name> SOURCES <files...> SEEDER <target> RUNS <n> MAX_LEN <bytes>)
# Builds <name>-fuzzer and adds the tests fuzz_<name>_build/_corpus/_seed and fuzz_<name>.
function(spoonbot_add_fuzzer)
    cmake_parse_arguments(F "" "NAME;SEEDER;RUNS;MAX_LEN" "SOURCES" ${ARGN})
    set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/${F_NAME}-fuzzer)
    add_custom_command(OUTPUT ${fuzzer}
        COMMAND ${SPOONBOT_CLANGXX} -std=c++17 -g -O2 -Wall -Wextra -Wpedantic
                -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/coverage-ignorelist.txt
                -I${PROJECT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/firmware
                -I${PROJECT_SOURCE_DIR}/tests/firmware/logic
                ${F_SOURCES} -o ${fuzzer}
        DEPENDS ${F_SOURCES} ${fuzz_headers} ${CMAKE_CURRENT_SOURCE_DIR}/coverage-ignorelist.txt
        COMMENT "Building the libFuzzer ${F_NAME} target with clang++"
        VERBATIM)
    if(SPOONBOT_BUILD_FUZZERS)
        add_custom_target(fuzz_${F_NAME} ALL DEPENDS ${fuzzer})
    else()
        add_custom_target(fuzz_${F_NAME} DEPENDS ${fuzzer})
    endif()

    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus-${F_NAME})
    add_test(NAME fuzz_${F_NAME}_build
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target fuzz_${F_NAME} ${F_SEEDER})
    add_test(NAME fuzz_${F_NAME}_corpus COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus})
    add_test(NAME fuzz_${F_NAME}_seed COMMAND ${F_SEEDER} ${corpus})
    add_test(NAME fuzz_${F_NAME}
             COMMAND ${fuzzer} -runs=${F_RUNS} -seed=1 -max_len=${F_MAX_LEN} ${corpus})
    set_tests_properties(fuzz_${F_NAME}_build PROPERTIES FIXTURES_SETUP fuzz_${F_NAME}_build LABELS fuzz)
    set_tests_properties(fuzz_${F_NAME}_corpus PROPERTIES FIXTURES_SETUP fuzz_${F_NAME}_corpus LABELS fuzz)
    set_tests_properties(fuzz_${F_NAME}_seed PROPERTIES
        FIXTURES_SETUP fuzz_${F_NAME}_seed
        FIXTURES_REQUIRED "fuzz_${F_NAME}_build;fuzz_${F_NAME}_corpus"
        DEPENDS fuzz_${F_NAME}_corpus LABELS fuzz)
    set_tests_properties(fuzz_${F_NAME} PROPERTIES
        FIXTURES_REQUIRED "fuzz_${F_NAME}_build;fuzz_${F_NAME}_seed" LABELS fuzz TIMEOUT 600)
    set(${F_NAME}_fuzzer ${fuzzer} PARENT_SCOPE)
endfunction()

add_executable(fuzz_seedcorpus fuzz_seedcorpus.cpp)
target_link_libraries(fuzz_seedcorpus PRIVATE spoonbot_protocol)
spoonbot_set_warnings(fuzz_seedcorpus)
spoonbot_add_fuzzer(NAME framedecoder SEEDER fuzz_seedcorpus RUNS ${SPOONBOT_FUZZ_RUNS} MAX_LEN 600
    SOURCES
        ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_framedecoder.cpp
        ${PROJECT_SOURCE_DIR}/protocol/cobs.cpp
        ${PROJECT_SOURCE_DIR}/protocol/crc16.cpp
        ${PROJECT_SOURCE_DIR}/protocol/framedecoder.cpp
        ${PROJECT_SOURCE_DIR}/protocol/frameencoder.cpp
        ${PROJECT_SOURCE_DIR}/protocol/messages.cpp)

add_executable(fuzz_controllerseeds fuzz_controllerseeds.cpp controllerops.h)
target_include_directories(fuzz_controllerseeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_controllerseeds PRIVATE spoonbot_protocol)
spoonbot_set_warnings(fuzz_controllerseeds)
file(GLOB controller_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/firmware/logic/*.cpp ${PROJECT_SOURCE_DIR}/protocol/*.cpp)
spoonbot_add_fuzzer(NAME controller SEEDER fuzz_controllerseeds RUNS ${SPOONBOT_FUZZ_CONTROLLER_RUNS}
    MAX_LEN 512
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_controller.cpp ${controller_sources})

# A long run from a corpus of its own, so the CI test's corpus stays small.
set(long_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus-controller-long)
add_custom_target(fuzz-long
    COMMAND ${CMAKE_COMMAND} -E make_directory ${long_corpus}
    COMMAND fuzz_controllerseeds ${long_corpus}
    COMMAND ${controller_fuzzer} -runs=${SPOONBOT_FUZZ_LONG_RUNS} -seed=1 -max_len=512
            -print_final_stats=1 ${long_corpus}
    DEPENDS fuzz_controller fuzz_controllerseeds
    COMMENT "Fuzzing the controller for ${SPOONBOT_FUZZ_LONG_RUNS} executions"
    USES_TERMINAL
    VERBATIM)
