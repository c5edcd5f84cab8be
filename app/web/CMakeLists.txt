# The browser's solver: app/web/wasm/ built by Emscripten, when emcc is found, into
# share/factstudio/factstudio-live.js, which `figures`, `watch` and `export` copy beside their
# pages. Without emcc the pages say that the Actuation panel was not built, and keep the rest.
find_program(FACT_EMCC emcc)
set(FACT_LIVE_MODULE ${PROJECT_BINARY_DIR}/share/factstudio/factstudio-live.js)
if(NOT FACT_EMCC)
  message(STATUS "emcc not found: the 3D views' Actuation panel (WebAssembly) is not built")
  return()
endif()
get_filename_component(FACT_EMSCRIPTEN_WRAPPER ${FACT_EMCC} REALPATH)
get_filename_component(FACT_EMSCRIPTEN_ROOT ${FACT_EMSCRIPTEN_WRAPPER} DIRECTORY)
set(FACT_EMSCRIPTEN_TOOLCHAIN ${FACT_EMSCRIPTEN_ROOT}/cmake/Modules/Platform/Emscripten.cmake)
if(NOT EXISTS ${FACT_EMSCRIPTEN_TOOLCHAIN})
  message(STATUS "emcc found, but not Emscripten's CMake toolchain file: the Actuation panel is not built")
  return()
endif()

# The header-only libraries, and only they, for the cross build (all of /usr/include would
# bring the host's C library in place of Emscripten's).
set(FACT_WASM_HEADERS ${CMAKE_CURRENT_BINARY_DIR}/headers)
find_path(FACT_NLOHMANN_DIR nlohmann/json.hpp REQUIRED)
find_path(FACT_FMT_DIR fmt/format.h REQUIRED)
file(MAKE_DIRECTORY ${FACT_WASM_HEADERS})
foreach(pair "Eigen;${EIGEN3_INCLUDE_DIR}/Eigen" "unsupported;${EIGEN3_INCLUDE_DIR}/unsupported" "nlohmann;${FACT_NLOHMANN_DIR}/nlohmann"
             "fmt;${FACT_FMT_DIR}/fmt")
  list(GET pair 0 name)
  list(GET pair 1 target)
  file(CREATE_LINK ${target} ${FACT_WASM_HEADERS}/${name} SYMBOLIC)
endforeach()

# Debian's Emscripten runs its optimizer on node with Debian's acorn, found by NODE_PATH (the
# link step sets it too: app/web/wasm/CMakeLists.txt).
set(FACT_EMSCRIPTEN_ENV ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs)
include(ExternalProject)
find_program(FACT_CCACHE ccache)
ExternalProject_Add(factstudio_live
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/wasm
  BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/wasm
  CMAKE_COMMAND ${FACT_EMSCRIPTEN_ENV} ${CMAKE_COMMAND}
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${FACT_EMSCRIPTEN_TOOLCHAIN} -DCMAKE_BUILD_TYPE=Release -DFACT_ROOT=${PROJECT_SOURCE_DIR}
             -DFACT_HEADERS=${FACT_WASM_HEADERS} $<$<BOOL:${FACT_CCACHE}>:-DCMAKE_CXX_COMPILER_LAUNCHER=${FACT_CCACHE}>
  INSTALL_COMMAND ${CMAKE_COMMAND} -E copy <BINARY_DIR>/factstudio-live.js ${FACT_LIVE_MODULE}
  BUILD_ALWAYS ON)
