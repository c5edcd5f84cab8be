cmake_minimum_required(VERSION 3.20)
project(FactStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FACT_BUILD_TESTS "Build the Catch2 test suites" ON)
option(FACT_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Warnings live in one INTERFACE target that every module links privately.
add_library(fact_warnings INTERFACE)
target_compile_options(fact_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                               -Wno-sign-conversion)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(FACT_BUILD_TESTS)
  enable_testing()
endif()

# Module libraries, dependencies pointing one way: fact <- geometry <- render <- app.
add_subdirectory(fact)
add_subdirectory(geometry)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(web)

if(FACT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FACT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
