# libFuzzer target for the frame decoder, built with clang++ (the host build may be gcc),
# and a bounded CTest run (label `fuzz`) over a seed corpus written by the real encoder.
# The fuzzer is part of `all` only with -DSPOONBOT_BUILD_FUZZERS=ON; otherwise the test
# builds it on demand through a fixture.
find_program(SPOONBOT_CLANGXX NAMES clang++ clang++-14)
if(NOT SPOONBOT_CLANGXX)
    message(STATUS "clang++ not found: the libFuzzer decoder test is skipped")
    return()
endif()

set(SPOONBOT_FUZZ_RUNS 200000 CACHE STRING "Executions of the bounded fuzz test")

set(fuzz_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_framedecoder.cpp
    ${PROJECT_SOURCE_DIR}/protocol/cobs.cpp
    ${PROJECT_SOURCE_DIR}/protocol/crc16.cpp
    ${PROJECT_SOURCE_DIR}/protocol/framedecoder.cpp
    ${PROJECT_SOURCE_DIR}/protocol/frameencoder.cpp
    ${PROJECT_SOURCE_DIR}/protocol/messages.cpp)
set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/framedecoder-fuzzer)
add_custom_command(OUTPUT ${fuzzer}
    COMMAND ${SPOONBOT_CLANGXX} -std=c++17 -g -O1 -Wall -Wextra -Wpedantic
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${PROJECT_SOURCE_DIR} ${fuzz_sources} -o ${fuzzer}
    DEPENDS ${fuzz_sources}
    COMMENT "Building the libFuzzer decoder target with clang++"
    VERBATIM)
if(SPOONBOT_BUILD_FUZZERS)
    add_custom_target(fuzz_framedecoder ALL DEPENDS ${fuzzer})
else()
    add_custom_target(fuzz_framedecoder DEPENDS ${fuzzer})
endif()

add_executable(fuzz_seedcorpus fuzz_seedcorpus.cpp)
target_link_libraries(fuzz_seedcorpus PRIVATE spoonbot_protocol)
spoonbot_set_warnings(fuzz_seedcorpus)

set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME fuzz_framedecoder_build
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target fuzz_framedecoder fuzz_seedcorpus)
add_test(NAME fuzz_framedecoder_corpus
         COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus})
add_test(NAME fuzz_framedecoder_seed COMMAND fuzz_seedcorpus ${corpus})
add_test(NAME fuzz_framedecoder
         COMMAND ${fuzzer} -runs=${SPOONBOT_FUZZ_RUNS} -seed=1 -max_len=600 ${corpus})
set_tests_properties(fuzz_framedecoder_build PROPERTIES FIXTURES_SETUP fuzz_build LABELS fuzz)
set_tests_properties(fuzz_framedecoder_corpus PROPERTIES FIXTURES_SETUP fuzz_corpus LABELS fuzz)
set_tests_properties(fuzz_framedecoder_seed PROPERTIES
    FIXTURES_SETUP fuzz_seed FIXTURES_REQUIRED "fuzz_build;fuzz_corpus" DEPENDS fuzz_framedecoder_corpus
    LABELS fuzz)
set_tests_properties(fuzz_framedecoder PROPERTIES
    FIXTURES_REQUIRED "fuzz_build;fuzz_seed" LABELS fuzz TIMEOUT 600)
