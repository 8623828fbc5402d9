# One cmocka executable per tests/test_<module>_<topic>.c, registered with
# ctest under the label <module>. Every test has SKIP_RETURN_CODE 77: a test
# that needs the shared data (GW_DATA_DIR, compiled in as the default; the
# environment variable GW_DATA_DIR overrides it at run time) and does not
# find it exits 77 (tests/support/gw_test.h gw_run_tests) and ctest reports
# it as Skipped. Tests link the static library with the
# heap wrapped (--wrap=malloc,...) so tests/support can count and fail
# allocations made by the library.
pkg_check_modules(CMOCKA QUIET IMPORTED_TARGET cmocka)
if(NOT CMOCKA_FOUND)
  message(FATAL_ERROR "cmocka not found: the tests need it (apt-get install libcmocka-dev), "
                      "or configure with -DGW_BUILD_TESTS=OFF (the release/demo preset does)")
endif()

add_library(gw_test_support STATIC support/gw_test.c)
target_include_directories(gw_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_compile_definitions(gw_test_support PUBLIC _POSIX_C_SOURCE=200809L
  PRIVATE GW_TEST_DEFAULT_DATA_DIR="${GW_DATA_DIR}" GW_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_compile_options(gw_test_support PRIVATE ${GW_WARNINGS})
target_link_libraries(gw_test_support PUBLIC PkgConfig::CMOCKA m)
target_include_directories(gw_test_support PUBLIC "${CMAKE_SOURCE_DIR}/include")

file(GLOB GW_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.c")
foreach(src IN LISTS GW_TEST_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  # tests/test_*_mpi.c: built and run under mpiexec -n 2 only when MPI is found.
  if(name MATCHES "_mpi$" AND (NOT MPI_C_FOUND OR NOT MPIEXEC_EXECUTABLE))
    message(STATUS "MPI (or mpiexec) not found: skipping ${name}")
    continue()
  endif()
  string(REGEX MATCH "^test_([a-z0-9]+)" _m "${name}")
  set(label "${CMAKE_MATCH_1}")
  add_executable(${name} "${src}")
  target_compile_options(${name} PRIVATE ${GW_WARNINGS})
  target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/lib")
  target_link_libraries(${name} PRIVATE gw_test_support gyrowec_static PkgConfig::CMOCKA m)
  target_link_options(${name} PRIVATE
    "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free")
  if(name MATCHES "_mpi$")
    target_link_libraries(${name} PRIVATE MPI::MPI_C)
    add_test(NAME ${name} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2
             --oversubscribe --allow-run-as-root $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${label}"
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1"
    TIMEOUT 600 SKIP_RETURN_CODE 77)
  if(name MATCHES "_mpi$")
    # OpenMPI's own start-up allocations are never freed (not gyrowec's):
    # leak checking is off for the MPI processes only; ASan/UBSan stay on.
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()

  # Runtime-tier tests run again against the float runtime (libgyrowec_f),
  # with the float tolerances of GW_TOL() (tests/support/gw_test.h).
  if(GW_BUILD_FLOAT AND label IN_LIST GW_RUNTIME_MODULES AND NOT name MATCHES "_mpi$")
    add_executable(${name}_f "${src}")
    target_compile_options(${name}_f PRIVATE ${GW_WARNINGS})
    target_include_directories(${name}_f PRIVATE "${CMAKE_SOURCE_DIR}/lib")
    target_link_libraries(${name}_f PRIVATE gw_test_support gyrowec_f_static PkgConfig::CMOCKA m)
    target_link_options(${name}_f PRIVATE
      "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free")
    add_test(NAME ${name}_f COMMAND ${name}_f)
    set_tests_properties(${name}_f PROPERTIES LABELS "${label};float" TIMEOUT 600 SKIP_RETURN_CODE 77)
  endif()
endforeach()

# The hostile caller of the v0.3 additions (test_v03_hostile.c, label v03,
# built above) again against the float runtime: its runtime-tier part only
# (the host-tier tests are compiled out under GW_USE_FLOAT).
if(GW_BUILD_FLOAT AND TEST test_v03_hostile)
  add_executable(test_v03_hostile_f test_v03_hostile.c)
  target_compile_options(test_v03_hostile_f PRIVATE ${GW_WARNINGS})
  target_include_directories(test_v03_hostile_f PRIVATE "${CMAKE_SOURCE_DIR}/lib")
  target_link_libraries(test_v03_hostile_f PRIVATE gw_test_support gyrowec_f_static PkgConfig::CMOCKA m)
  target_link_options(test_v03_hostile_f PRIVATE
    "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free")
  add_test(NAME test_v03_hostile_f COMMAND test_v03_hostile_f)
  set_tests_properties(test_v03_hostile_f PROPERTIES LABELS "v03;float" TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

# ---- "old caller": the v0.1.0 public headers (frozen in tests/abi_v010/gyrowec)
# against the current shared library, compared with a current-header build.
foreach(_v old new)
  add_executable(abi_v010_caller_${_v} abi_v010/old_caller.c)
  target_link_libraries(abi_v010_caller_${_v} PRIVATE gyrowec m)
  target_compile_options(abi_v010_caller_${_v} PRIVATE ${GW_WARNINGS})
endforeach()
# the frozen headers replace the current ones (BEFORE: searched first)
target_include_directories(abi_v010_caller_old BEFORE PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/abi_v010")
add_test(NAME abi_v010_old_caller
         COMMAND ${CMAKE_COMMAND} -DOLD=$<TARGET_FILE:abi_v010_caller_old>
                 -DNEW=$<TARGET_FILE:abi_v010_caller_new> -P "${CMAKE_CURRENT_SOURCE_DIR}/abi_v010/compare.cmake")
set_tests_properties(abi_v010_old_caller PROPERTIES LABELS "common" TIMEOUT 120)

# The design optimiser needs NLopt; without it its test exits 77 (skipped, visibly).
if(TEST test_design_optimize)
  set_tests_properties(test_design_optimize PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(TEST test_design_mpi)
  set_tests_properties(test_design_mpi PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The firmware option GW_NO_ENERGY_AUDIT (docs/embedding.md): the runtime
# sources compiled without the pitch-only simulator's energy integrals.
add_executable(test_sim_noaudit noaudit/test_sim_noaudit.c ${GW_RUNTIME_SOURCES})
target_compile_definitions(test_sim_noaudit PRIVATE GW_NO_ENERGY_AUDIT GW_BUILDING_LIBRARY GW_BUILDING_RUNTIME)
target_include_directories(test_sim_noaudit PRIVATE "${CMAKE_SOURCE_DIR}/include" "${CMAKE_SOURCE_DIR}/lib")
target_compile_options(test_sim_noaudit PRIVATE ${GW_WARNINGS})
target_link_libraries(test_sim_noaudit PRIVATE gw_test_support PkgConfig::CMOCKA m)
target_link_options(test_sim_noaudit PRIVATE
  "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free")
add_test(NAME test_sim_noaudit COMMAND test_sim_noaudit)
set_tests_properties(test_sim_noaudit PROPERTIES LABELS "sim" TIMEOUT 600 SKIP_RETURN_CODE 77)

# The firmware option GW_NO_REASONS (docs/embedding.md): the runtime sources
# compiled without the reason strings of the _check_reason functions.
add_executable(test_sim_noreasons noreasons/test_sim_noreasons.c ${GW_RUNTIME_SOURCES})
target_compile_definitions(test_sim_noreasons PRIVATE GW_NO_REASONS GW_BUILDING_LIBRARY GW_BUILDING_RUNTIME)
target_include_directories(test_sim_noreasons PRIVATE "${CMAKE_SOURCE_DIR}/include" "${CMAKE_SOURCE_DIR}/lib")
target_compile_options(test_sim_noreasons PRIVATE ${GW_WARNINGS})
target_link_libraries(test_sim_noreasons PRIVATE gw_test_support PkgConfig::CMOCKA m)
target_link_options(test_sim_noreasons PRIVATE
  "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free")
add_test(NAME test_sim_noreasons COMMAND test_sim_noreasons)
set_tests_properties(test_sim_noreasons PROPERTIES LABELS "sim" TIMEOUT 600)

