# Examples link the shared library exactly as users do. Each examples/<name>.c
# is one program. The "demo" test runs the main example (README Quick start).
file(GLOB GW_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.c")
foreach(src IN LISTS GW_EXAMPLE_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  # examples/*_mpi.c need MPI and are built only when it is found.
  if(name MATCHES "_mpi$" AND NOT MPI_C_FOUND)
    continue()
  endif()
  add_executable(${name} "${src}")
  if(name MATCHES "_mpi$")
    target_link_libraries(${name} PRIVATE MPI::MPI_C)
  endif()
  # outputs go to <name>_out/ here (examples/gw_example.h), never the current directory
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L
    GW_EXAMPLES_OUT_BASE="${CMAKE_CURRENT_BINARY_DIR}" GW_EXAMPLES_DATA_DIR="${GW_DATA_DIR}")
  target_compile_options(${name} PRIVATE ${GW_WARNINGS})
  target_link_libraries(${name} PRIVATE gyrowec::gyrowec m Threads::Threads ${CMAKE_DL_LIBS})
endforeach()

# The main example run by `cmake --workflow --preset demo`.
if(TARGET auv_paper)
  add_test(NAME demo COMMAND auv_paper --out "${CMAKE_CURRENT_BINARY_DIR}/auv_paper_out")
else()
  add_test(NAME demo COMMAND hydro_info "${CMAKE_CURRENT_SOURCE_DIR}/data/paper_kernel.csv")
endif()
set_tests_properties(demo PROPERTIES LABELS "demo;examples")

# design_site writes into the build tree by default, never the source tree.
if(TARGET design_site)
  target_compile_definitions(design_site PRIVATE
    GW_EXAMPLE_OUT_DEFAULT="${CMAKE_CURRENT_BINARY_DIR}/design_site_out")
endif()

# hydro_info --whole-body on a shared raw BEM file (the MIMO radiation fit);
# exits 77 (skipped) without the shared data.
if(TARGET hydro_info)
  add_test(NAME example_hydro_info_whole_body
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/tests/hydro_info_whole_body.sh"
                   $<TARGET_FILE:hydro_info> "${GW_DATA_DIR}")
  set_tests_properties(example_hydro_info_whole_body PROPERTIES LABELS "examples;radfit"
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1" TIMEOUT 120 SKIP_RETURN_CODE 77)
  # --export-h5, then the export read back: the same pair table (issue 21)
  add_test(NAME example_hydro_info_export
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/tests/hydro_info_export.sh"
                   $<TARGET_FILE:hydro_info> "${GW_DATA_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example_hydro_info_export PROPERTIES LABELS "examples;hydro"
    TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()

# fit_radiation --csv/--png: the CSV's folder created, write failures and
# --png without --csv are errors (exit status), on the repository's paper kernel
if(TARGET fit_radiation)
  add_test(NAME example_fit_radiation_csv
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/tests/fit_radiation_csv.sh"
                   $<TARGET_FILE:fit_radiation> "${CMAKE_CURRENT_SOURCE_DIR}/data/paper_kernel.csv"
                   "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example_fit_radiation_csv PROPERTIES LABELS "examples;radfit"
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1" TIMEOUT 120)
endif()

# malformed option values are refused (exit 2) before any work
if(TARGET fit_radiation AND TARGET hydro_info)
  add_test(NAME example_bad_options
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/tests/bad_options.sh" "${CMAKE_CURRENT_BINARY_DIR}"
                   "${CMAKE_CURRENT_SOURCE_DIR}/data/paper_kernel.csv" "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example_bad_options PROPERTIES LABELS examples TIMEOUT 120)
endif()

# auv_budget reads CSV tables: through the library's regular-file-only,
# size-capped open (lib/common/file_io.h), compiled into the program since
# the gwi_ functions are hidden in libgyrowec.
if(TARGET auv_budget)
  target_sources(auv_budget PRIVATE "${PROJECT_SOURCE_DIR}/lib/io/file_io.c")
  target_include_directories(auv_budget PRIVATE "${PROJECT_SOURCE_DIR}/lib")
endif()

# decay_test: the synthetic decay identified and used in the paper's case (no gnuplot in the test)
if(TARGET decay_test)
  add_test(NAME example_decay_test
           COMMAND decay_test --no-png --out "${CMAKE_CURRENT_BINARY_DIR}/decay_test_out")
  set_tests_properties(example_decay_test PROPERTIES LABELS "examples;radfit"
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1" TIMEOUT 120)
endif()
