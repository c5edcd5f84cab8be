# A program that uses only FACT Studio's FACT core, as a lab's own tool would: through the
# installed CMake package (default), or with FACT Studio as a subproject (FACT_SUBPROJECT).
# As a subproject, a second program links only the studio's model library (FactStudio::model:
# Eigen and header-only fmt), as the Python module and the WebAssembly build do.
cmake_minimum_required(VERSION 3.20)
project(fact_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(FACT_SUBPROJECT "" CACHE PATH "FACT Studio's source folder, to use it with add_subdirectory")
if(FACT_SUBPROJECT)
  set(FACT_BUILD_APP OFF CACHE BOOL "")
  add_subdirectory(${FACT_SUBPROJECT} factstudio)
else()
  find_package(FactStudio 0.2 REQUIRED)
endif()
add_executable(fig10_pfs main.cpp)
target_link_libraries(fig10_pfs PRIVATE FactStudio::fact)
if(FACT_SUBPROJECT)
  add_executable(fig10_pose fig10_pose.cpp)
  target_link_libraries(fig10_pose PRIVATE FactStudio::model)
endif()
