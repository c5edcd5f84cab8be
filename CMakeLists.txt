cmake_minimum_required(VERSION 3.20)
project(FactStudio VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "FACT analysis, synthesis and figures of soft parallel robots made of active constraints")

# Built on its own, everything is on. Used as a subproject (add_subdirectory), only the
# libraries are built: no tests, benchmarks or install rules, and every target name starts
# with factstudio_ (the ones to link are the aliases FactStudio::fact, FactStudio::fact_static
# and FactStudio::model).
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" FACT_TOP_LEVEL)
option(FACT_BUILD_APP "Build the factstudio program and its modules (needs Embree, CGAL, assimp, OSMesa, ...)" ON)
option(FACT_BUILD_MODEL "Build the studio's model library FactStudio::model (Eigen and header-only fmt; on with the app)" ON)
option(FACT_BUILD_TESTS "Build the Catch2 test suites" ${FACT_TOP_LEVEL})
option(FACT_BUILD_BENCH "Build the Google Benchmark programs" ${FACT_TOP_LEVEL})
option(FACT_BUILD_LIVE "Build the 3D views' live solver (WebAssembly, when emcc is found)" ON)
option(FACT_BUILD_PYTHON "Build the Python package factstudio (pybind11, when found)" ON)
option(FACT_INSTALL "Install rules and packaging" ${FACT_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(FACT_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  # ccache with paths relative to the source folder, so that another clone of the same
  # commit (a CI run, a git worktree) hits the same cache entries.
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
  endif()
endif()
set(CMAKE_INSTALL_DOCDIR share/doc/factstudio CACHE PATH "Documentation (README, LICENSE, docs/)")
include(GNUInstallDirs)

# Warnings live in one INTERFACE target that every module links privately.
add_library(factstudio_warnings INTERFACE)
target_compile_options(factstudio_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                     -Wno-sign-conversion)

# The libraries a build was made with, for `factstudio --version` (app/commands/build_info.h.in).
function(fact_record_version name version)
  set_property(GLOBAL APPEND PROPERTY FACT_LIBRARY_VERSIONS "${name}=${version}")
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
fact_record_version(Eigen "${Eigen3_VERSION}")

if(FACT_BUILD_TESTS AND NOT FACT_BUILD_APP)
  message(FATAL_ERROR "The tests need the program: FACT_BUILD_TESTS=ON needs FACT_BUILD_APP=ON")
endif()
if(FACT_BUILD_TESTS)
  enable_testing()
endif()

# Module libraries, dependencies pointing one way: fact <- geometry <- render <- app.
add_subdirectory(fact)
if(FACT_BUILD_MODEL OR FACT_BUILD_APP)
  add_subdirectory(app/model)
endif()
if(FACT_BUILD_APP)
  add_subdirectory(geometry)
  add_subdirectory(render)
  add_subdirectory(app)
  add_subdirectory(web)
  if(FACT_BUILD_LIVE)
    add_subdirectory(app/web)
  endif()
  if(FACT_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
endif()

if(FACT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FACT_BUILD_BENCH AND FACT_BUILD_APP)
  add_subdirectory(bench)
endif()
if(FACT_INSTALL)
  include(cmake/install.cmake)
endif()
