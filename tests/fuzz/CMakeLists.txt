# Fuzz harnesses (tools/fuzz.sh runs them). With FACT_FUZZ=ON and clang: the libFuzzer
# programs fuzz_NAME. In every build: replay_NAME runs the inputs kept in regressions/NAME
# (what fuzzing once found) and the seeds, as CTest tests.
option(FACT_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
foreach(h scene points units mesh)
  set(lib FactStudio::app)
  if(h STREQUAL "mesh")
    set(lib FactStudio::geometry)
  endif()
  if(FACT_FUZZ)
    add_executable(fuzz_${h} ${h}_fuzz.cpp)
    target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${h} PRIVATE ${lib})
  endif()
  add_executable(replay_${h} ${h}_fuzz.cpp replay_main.cpp)
  target_link_libraries(replay_${h} PRIVATE ${lib} factstudio_warnings)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h})
  endif()
  add_test(NAME "fuzz regressions: ${h}" COMMAND replay_${h} ${inputs})
  set_tests_properties("fuzz regressions: ${h}" PROPERTIES TIMEOUT 60)  # a hang is a finding too
endforeach()
