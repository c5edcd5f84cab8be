# The live robot (app/web/live_robot.h) compiled to WebAssembly by Emscripten: one classic
# script, factstudio-live.js, with the module embedded (a page opened from file:// can fetch
# no .wasm file). Configured by the top-level build with Emscripten's toolchain file
# (app/web/CMakeLists.txt); FACT_ROOT is the source tree, FACT_HEADERS a folder holding the
# header-only libraries it needs (Eigen, nlohmann-json, fmt) and nothing else of /usr/include.
cmake_minimum_required(VERSION 3.16)
project(factstudio_live CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(FACT_FACT_SOURCES rigid_transform screw stiffness mechanism spaces fact_type fact_library actuation point_twist tca analysis synthesis rod
                      arrowhead large_deflection least_squares)
list(TRANSFORM FACT_FACT_SOURCES PREPEND ${FACT_ROOT}/fact/)
list(TRANSFORM FACT_FACT_SOURCES APPEND .cpp)
add_executable(factstudio-live
  ${FACT_ROOT}/app/web/live_module.cpp ${FACT_ROOT}/app/web/live_robot.cpp
  ${FACT_ROOT}/app/model/motions.cpp ${FACT_ROOT}/app/model/model_json.cpp ${FACT_ROOT}/app/model/unit_json.cpp
  ${FACT_ROOT}/app/scene/units.cpp ${FACT_ROOT}/app/scene/scene_types.cpp
  ${FACT_ROOT}/geometry/part_frames.cpp
  ${FACT_FACT_SOURCES})
target_include_directories(factstudio-live PRIVATE ${FACT_ROOT} ${FACT_HEADERS})
target_compile_definitions(factstudio-live PRIVATE FMT_HEADER_ONLY NDEBUG)
# The model reports a user's mistake by an exception: the module must catch them.
target_compile_options(factstudio-live PRIVATE -O3 -fwasm-exceptions -msimd128)
target_link_options(factstudio-live PRIVATE -O3 -fwasm-exceptions -msimd128 -sSINGLE_FILE=1 -sMODULARIZE=1 -sEXPORT_NAME=factLiveModule -sALLOW_MEMORY_GROWTH=1
                    -sEXPORTED_FUNCTIONS=_factLiveLoad,_factLiveSolve,_factLiveFree -sEXPORTED_RUNTIME_METHODS=cwrap -sENVIRONMENT=web,node)
# Debian's Emscripten optimizes the script on node with Debian's acorn, found by NODE_PATH
# (the node first on PATH may be another one).
set_target_properties(factstudio-live PROPERTIES CXX_LINKER_LAUNCHER "${CMAKE_COMMAND};-E;env;NODE_PATH=/usr/share/nodejs")
