find_package(benchmark REQUIRED)
add_executable(analysis_bench analysis_bench.cpp)
target_include_directories(analysis_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(analysis_bench PRIVATE FactStudio::fact_static benchmark::benchmark factstudio_warnings)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE factstudio_app benchmark::benchmark factstudio_warnings)
target_compile_definitions(render_bench PRIVATE FACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(watch_bench watch_bench.cpp)
target_include_directories(watch_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(watch_bench PRIVATE factstudio_app benchmark::benchmark factstudio_warnings)
target_compile_definitions(watch_bench PRIVATE FACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(large_deflection_bench large_deflection_bench.cpp)
target_include_directories(large_deflection_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(large_deflection_bench PRIVATE FactStudio::fact_static benchmark::benchmark factstudio_warnings)

add_executable(render_quality render_quality.cpp)
target_link_libraries(render_quality PRIVATE factstudio_app factstudio_warnings)
target_compile_definitions(render_quality PRIVATE FACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(study_bench study_bench.cpp)
target_link_libraries(study_bench PRIVATE factstudio_app benchmark::benchmark factstudio_warnings)
target_compile_definitions(study_bench PRIVATE FACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(workspace_bench workspace_bench.cpp)
target_link_libraries(workspace_bench PRIVATE factstudio_app benchmark::benchmark factstudio_warnings)
target_compile_definitions(workspace_bench PRIVATE FACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(live_bench live_bench.cpp)
target_link_libraries(live_bench PRIVATE factstudio_app factstudio_warnings)
