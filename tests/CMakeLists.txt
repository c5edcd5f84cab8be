find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main, compiled once and shared by every suite.
add_library(factstudio_test_main OBJECT support/test_main.cpp)
target_link_libraries(factstudio_test_main PUBLIC Catch2::Catch2)

# The sanitizer build (tools/sanitize.sh) repeats the suite under ASan and UBSan, except the
# test cases tagged [browser] (what they check is Chromium's reading of our pages, and
# Chromium is not instrumented) and [repetition] (one code path run many times for a
# numeric property, each run as sanitized in other tests; under UBSan's checks on every
# Eigen coefficient the two cost 170 s). [mutation], the longest under the sanitizers
# (330 s), is registered on its own so that CTest starts it first.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(FACT_SANITIZED ON)
  set(FACT_TEST_SPEC "~[mutation]~[browser]~[repetition]")
else()
  set(FACT_SANITIZED OFF)
  set(FACT_TEST_SPEC "~[mutation]")
endif()

function(fact_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} $<TARGET_OBJECTS:factstudio_test_main> ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${ARG_LIBS} factstudio_warnings)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " TEST_SPEC "${FACT_TEST_SPEC}")
endfunction()

fact_test_suite(fact_tests LIBS FactStudio::fact_static SOURCES
  fact/twist_test.cpp
  fact/screw_test.cpp
  fact/stiffness_test.cpp
  fact/spaces_test.cpp
  fact/fact_type_test.cpp
  fact/actuation_test.cpp
  fact/point_twist_test.cpp
  fact/paper_tables_test.cpp
  fact/tca_test.cpp
  fact/synthesis_test.cpp
  fact/rod_test.cpp
  fact/large_deflection_test.cpp
  fact/fact_type_geometry_test.cpp
  fact/arrowhead_test.cpp
  fact/workspace_test.cpp)

fact_test_suite(geometry_tests LIBS FactStudio::geometry SOURCES geometry/extent_test.cpp geometry/figure_test.cpp geometry/mesh_import_test.cpp geometry/isolated_import_test.cpp geometry/tca_mesh_test.cpp geometry/part_frames_test.cpp geometry/workspace_shape_test.cpp)
fact_test_suite(render_tests LIBS FactStudio::render SOURCES render/image_test.cpp render/image_diff_test.cpp render/ray_tracer_test.cpp render/png_test.cpp render/rasterizer_test.cpp render/text_test.cpp render/plot_test.cpp render/sample_sequence_test.cpp render/video_test.cpp)

fact_test_suite(app_tests LIBS FactStudio::app SOURCES
  app/units_test.cpp
  app/commands_test.cpp
  app/parts_test.cpp
  app/export_test.cpp
  app/scene_test.cpp
  app/cli_test.cpp
  app/golden_test.cpp
  app/animate_test.cpp
  app/synthesize_test.cpp
  app/gallery_test.cpp
  app/figure_layout_test.cpp
  app/operating_point_test.cpp
  app/watch_test.cpp
  app/large_deflection_test.cpp
  app/robustness_test.cpp
  app/mutation_test.cpp
  app/study_test.cpp
  app/untrusted_scene_test.cpp
  app/model_json_test.cpp
  app/workspace_test.cpp app/live_robot_test.cpp app/actuation_panel_test.cpp
  app/expression_test.cpp app/parametric_scene_test.cpp app/regression_test.cpp)
target_compile_definitions(app_tests PRIVATE
  FACTSTUDIO_BIN="$<TARGET_FILE:factstudio>"
  FACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FACT_LIVE_MODULE_BUILT=$<BOOL:$<TARGET_EXISTS:factstudio_live>>)
add_dependencies(app_tests factstudio)
if(TARGET factstudio_live)
  add_dependencies(app_tests factstudio_live)
endif()
add_test(NAME "app_tests: Mutated scenes give a report or a located error, never an internal error" COMMAND app_tests "[mutation]")
set_tests_properties("app_tests: Mutated scenes give a report or a located error, never an internal error" PROPERTIES COST 900)
add_subdirectory(fuzz)

# The installation: files, FACT-only consumers (CMake package, pkg-config, subproject), and
# the installed program through every documented example (tests/install/). Not in the
# sanitizer build, whose instrumented libfact a plain consumer cannot link.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(install_test bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install-test)
  add_test(NAME "install: a prefix with its files, man page and completions" COMMAND ${install_test} prefix)
  add_test(NAME "install: programs built on the FACT core and on the model library" COMMAND ${install_test} consumers)
  add_test(NAME "install: every documented example, run by the installed program" COMMAND ${install_test} examples)
  set_tests_properties("install: a prefix with its files, man page and completions" PROPERTIES FIXTURES_SETUP install_prefix COST 1000)
  # The two longest tests of the suite: started first (COST), beside each other.
  set_tests_properties("install: programs built on the FACT core and on the model library" "install: every documented example, run by the installed program"
                       PROPERTIES FIXTURES_REQUIRED install_prefix TIMEOUT 900 COST 990)
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME "install: the Debian package, its contents and lintian"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb-test)
  set_tests_properties("install: the Debian package, its contents and lintian" PROPERTIES TIMEOUT 300 COST 500)
endif()

# A one-node Slurm cluster (munge, slurmctld, slurmd) in the test's own folder runs the
# shipped job array for a 4-shard sweep; the merge must equal the unsharded run. It fails,
# saying why, when the cluster cannot start. Regular build only, like the install tests.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME "slurm: a sharded sweep on a one-node cluster merges into the unsharded output"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:factstudio> ${CMAKE_CURRENT_BINARY_DIR}/slurm-test)
  set_tests_properties("slurm: a sharded sweep on a one-node cluster merges into the unsharded output" PROPERTIES TIMEOUT 300 COST 400 RUN_SERIAL FALSE)
endif()

# #include lines point one way, between the modules and between app/'s folders; the check
# itself must catch a back-edge planted in a copy of the tree.
add_test(NAME "layers: includes point one way" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME "test names: every one runs under CTest as itself" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/check_test_names.py ${PROJECT_SOURCE_DIR})
add_test(NAME "layers: a planted back-edge is reported" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes.py --planted ${PROJECT_SOURCE_DIR})

# Every paper scene's JSON report against the schemas in docs/schema/ (Debian's
# python3-jsonschema). Regular build only: the checking is the validator's, and the analyses it
# validates run sanitized in the CLI tests.
if(NOT FACT_SANITIZED)
  add_test(NAME "reports: JSON of every paper scene validates against docs/schema"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_reports.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:factstudio>)
  # The scene format's schema: every shipped and documented scene accepted, a list of bad ones
  # rejected by it and by the reader alike.
  add_test(NAME "scenes: every shipped and documented scene validates against docs/schema/scene.schema.json"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_scenes.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:factstudio>)
endif()

# The Python package (python/) against the command line, with Debian's pytest.
if(TARGET factstudio_python)
  add_test(NAME "python: the factstudio package is the command line's numbers, arrays and pixels"
           COMMAND ${FACT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties("python: the factstudio package is the command line's numbers, arrays and pixels" PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FACTSTUDIO_BIN=$<TARGET_FILE:factstudio>")
endif()
# The examples, run as a user runs them: the lab script, and the notebook top to bottom,
# headless, from a copy in the build tree (the notebook writes its figure where it runs).
# PATH puts Debian's python3 first, which the notebook's kernel is.
if(TARGET factstudio_python)
  set(FACT_EXAMPLES_RUN ${CMAKE_CURRENT_BINARY_DIR}/examples-run)
  file(MAKE_DIRECTORY ${FACT_EXAMPLES_RUN})
  configure_file(${PROJECT_SOURCE_DIR}/examples/fig10.ipynb ${FACT_EXAMPLES_RUN}/fig10.ipynb COPYONLY)
  set(FACT_EXAMPLES_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PATH=/usr/bin:/bin;FACT_SCENE=${PROJECT_SOURCE_DIR}/scenes/fig10-tca-robot.yaml")
  add_test(NAME "python: examples/fig10_pressure_sweep.py" COMMAND ${FACT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/fig10_pressure_sweep.py
           WORKING_DIRECTORY ${FACT_EXAMPLES_RUN})
  set_tests_properties("python: examples/fig10_pressure_sweep.py" PROPERTIES ENVIRONMENT "${FACT_EXAMPLES_ENV}" PASS_REGULAR_EXPRESSION "wrote fig10_pressure_sweep.png")
  find_program(FACT_NBCONVERT jupyter-nbconvert)
  if(FACT_NBCONVERT)
    add_test(NAME "python: examples/fig10.ipynb runs top to bottom" COMMAND ${FACT_NBCONVERT} --to notebook --execute --output executed.ipynb fig10.ipynb
             WORKING_DIRECTORY ${FACT_EXAMPLES_RUN})
    set_tests_properties("python: examples/fig10.ipynb runs top to bottom" PROPERTIES ENVIRONMENT "${FACT_EXAMPLES_ENV}")
  endif()
endif()
