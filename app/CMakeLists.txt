# Command line, scene files, units and reports: wires the modules together.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

add_library(app_core units.cpp scene.cpp motions.cpp report.cpp points_file.cpp figures.cpp animate.cpp export.cpp synthesize.cpp render_jobs.cpp gallery.cpp watch.cpp)
add_library(fact::app ALIAS app_core)
target_link_libraries(app_core PUBLIC fact::render nlohmann_json::nlohmann_json PRIVATE yaml-cpp fmt::fmt fact_warnings)

add_executable(factstudio main.cpp)
target_link_libraries(factstudio PRIVATE app_core CLI11::CLI11 fmt::fmt fact_warnings)
