# Command line, scene files, units and reports: wires the modules together.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
fact_record_version(yaml-cpp "${yaml-cpp_VERSION}")
fact_record_version(nlohmann_json "${nlohmann_json_VERSION}")
fact_record_version(fmt "${fmt_VERSION}")
fact_record_version(CLI11 "${CLI11_VERSION}")

get_property(versions GLOBAL PROPERTY FACT_LIBRARY_VERSIONS)
set(FACT_LIBRARY_VERSION_LINES "")
foreach(entry IN LISTS versions)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 name)
  list(LENGTH pair n)
  set(version "(version unknown)")
  if(n GREATER 1)
    list(GET pair 1 version)
  endif()
  string(APPEND FACT_LIBRARY_VERSION_LINES "    {\"${name}\", \"${version}\"},\n")
endforeach()
configure_file(commands/build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/commands/build_info.h @ONLY)

add_library(factstudio_app
  scene/scene.cpp scene/scene_paths.cpp scene/scene_expand.cpp scene/expression.cpp scene/points_file.cpp scene/desired_motions.cpp
  output/report.cpp output/report_csv.cpp output/figures.cpp output/animate.cpp output/export.cpp output/render_jobs.cpp output/gallery.cpp output/synthesis_report.cpp output/workspace_report.cpp output/regression.cpp output/regression_report.cpp
  studies/design_outcome.cpp studies/study.cpp studies/shards.cpp studies/sweep.cpp studies/tolerance.cpp studies/tolerance_figures.cpp studies/fit.cpp
  watch/watch.cpp web/live_robot.cpp)
add_library(FactStudio::app ALIAS factstudio_app)
target_link_libraries(factstudio_app PUBLIC FactStudio::model FactStudio::render nlohmann_json::nlohmann_json PRIVATE yaml-cpp fmt::fmt factstudio_warnings)

# The commands, one file each (commands/table.cpp lists them), and main, which dispatches.
add_library(factstudio_commands STATIC
  commands/common.cpp commands/table.cpp commands/help.cpp commands/version.cpp
  commands/analyze.cpp commands/loads.cpp commands/points_twist.cpp commands/render.cpp commands/turntable.cpp
  commands/animate.cpp commands/export.cpp commands/figures.cpp commands/watch.cpp commands/synthesize.cpp commands/diff.cpp
  commands/sweep.cpp commands/workspace.cpp commands/tolerance.cpp commands/fit.cpp commands/merge.cpp commands/expand.cpp)
target_include_directories(factstudio_commands PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(factstudio_commands PUBLIC factstudio_app CLI11::CLI11 PRIVATE fmt::fmt factstudio_warnings)

add_executable(factstudio main.cpp)
target_link_libraries(factstudio PRIVATE factstudio_commands factstudio_warnings)

# The man page and the bash and zsh completions, written by the program from its command
# table, so that they always list the commands and options it has.
set(FACT_GENERATED_DOCS ${PROJECT_BINARY_DIR}/share/man/man1/factstudio.1.gz ${PROJECT_BINARY_DIR}/share/completion/factstudio
                        ${PROJECT_BINARY_DIR}/share/completion/_factstudio)
add_custom_command(OUTPUT ${FACT_GENERATED_DOCS}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/man/man1 ${PROJECT_BINARY_DIR}/share/completion
                   COMMAND factstudio help --format man > ${PROJECT_BINARY_DIR}/share/man/man1/factstudio.1
                   COMMAND gzip -9nf ${PROJECT_BINARY_DIR}/share/man/man1/factstudio.1
                   COMMAND factstudio help --format bash > ${PROJECT_BINARY_DIR}/share/completion/factstudio
                   COMMAND factstudio help --format zsh > ${PROJECT_BINARY_DIR}/share/completion/_factstudio
                   DEPENDS factstudio
                   COMMENT "Writing the man page and shell completions")
add_custom_target(factstudio_docs ALL DEPENDS ${FACT_GENERATED_DOCS})
