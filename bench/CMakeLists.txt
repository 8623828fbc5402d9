# Benchmark programs: built, never run by ctest (timing is not a test).
# Results go to docs/benchmarks.md with machine and date.
file(GLOB GW_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.c")
foreach(src IN LISTS GW_BENCH_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L)
  target_compile_options(${name} PRIVATE ${GW_WARNINGS})
  target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/lib" "${CMAKE_SOURCE_DIR}/examples")
  target_link_libraries(${name} PRIVATE gyrowec_static m)
endforeach()

# bench_sizes again against the float runtime (docs/embedding.md quotes both).
if(GW_BUILD_FLOAT AND TARGET gyrowec_f_static)
  add_executable(bench_sizes_f bench_sizes.c)
  target_compile_definitions(bench_sizes_f PRIVATE _POSIX_C_SOURCE=200809L)
  target_compile_options(bench_sizes_f PRIVATE ${GW_WARNINGS})
  target_link_libraries(bench_sizes_f PRIVATE gyrowec_f_static m)
endif()

# bench_long_run against the float runtime: days of simulated time in float
# (docs/embedding.md, "Long runs in float").
if(GW_BUILD_FLOAT AND TARGET gyrowec_f_static)
  add_executable(bench_long_run_f bench_long_run.c)
  target_compile_definitions(bench_long_run_f PRIVATE _POSIX_C_SOURCE=200809L)
  target_compile_options(bench_long_run_f PRIVATE ${GW_WARNINGS})
  target_link_libraries(bench_long_run_f PRIVATE gyrowec_f_static m)
  # 30 simulated days in float against the double build (issue 25): label
  # "long", outside the default run (the test and asan presets exclude it);
  # .ci/run runs it explicitly (ctest -L long, ~1-2 min).
  if(GW_BUILD_TESTS)
    set(_lr "${CMAKE_CURRENT_BINARY_DIR}/long_run")
    add_test(NAME long_run_double COMMAND bench_long_run --days 30 --out "${_lr}/double.txt")
    add_test(NAME long_run_float COMMAND bench_long_run_f --days 30 --compare "${_lr}/double.txt"
             --max-residual 1e-5 --motion-tol 1e-4)
    add_test(NAME long_run_dir COMMAND ${CMAKE_COMMAND} -E make_directory "${_lr}")
    set_tests_properties(long_run_dir PROPERTIES LABELS long FIXTURES_SETUP long_run_dir)
    set_tests_properties(long_run_double PROPERTIES LABELS long TIMEOUT 900
                         FIXTURES_REQUIRED long_run_dir FIXTURES_SETUP long_run_ref)
    set_tests_properties(long_run_float PROPERTIES LABELS long TIMEOUT 900 FIXTURES_REQUIRED long_run_ref)
    # the same 30 days with a frequency-tracking controller in the loop (before v0.3
    # the float controller stopped after 1.5 days: its float time stamps stopped
    # increasing); ~2 + 1.5 min
    add_test(NAME long_run_control_double COMMAND bench_long_run --days 30 --controller
             --out "${_lr}/control_double.txt")
    add_test(NAME long_run_control_float COMMAND bench_long_run_f --days 30 --controller
             --compare "${_lr}/control_double.txt" --max-residual 1e-5 --motion-tol 1e-4)
    set_tests_properties(long_run_control_double PROPERTIES LABELS long TIMEOUT 900
                         FIXTURES_REQUIRED long_run_dir FIXTURES_SETUP long_run_control_ref)
    set_tests_properties(long_run_control_float PROPERTIES LABELS long TIMEOUT 900
                         FIXTURES_REQUIRED long_run_control_ref)
  endif()
endif()
