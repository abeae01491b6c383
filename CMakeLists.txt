cmake_minimum_required(VERSION 3.25)
project(spoonbot
    VERSION 0.1.0
    DESCRIPTION "Spoon-feeding robot arm: trajectory planning, teaching and control"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(SPOONBOT_BUILD_TESTS "Build the Qt Test suites" ON)
option(SPOONBOT_BUILD_BENCHMARKS "Build the spoonbot-bench benchmark target" OFF)
option(SPOONBOT_BUILD_GUI "Build the Qt Widgets application" ON)
option(SPOONBOT_BUILD_FIRMWARE "Build the Arduino Mega firmware when avr-gcc is found" ON)
option(SPOONBOT_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(SPOONBOT_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts Svg)
endif()
if(SPOONBOT_BUILD_TESTS)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
endif()
qt_standard_project_setup()

include(GNUInstallDirs)
# Reverse-DNS id of the desktop entry, AppStream file and Wayland app id: one place for all three.
set(SPOONBOT_APP_ID org.spoonbot.spoonbot)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SpoonbotWarnings)

add_subdirectory(protocol)
add_subdirectory(core)
add_subdirectory(app)
if(SPOONBOT_BUILD_GUI)
    add_subdirectory(ui)
endif()
# Always: the portable firmware logic also runs the simulated robot on the host.
add_subdirectory(firmware)
add_subdirectory(docs)
if(SPOONBOT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
add_subdirectory(packaging)
