# SPDX-License-Identifier: BSD-3-Clause
# Octave MEX gateway (gyrowec_mex.mex), built with mkoctfile --mex when
# Octave's development files are present (Debian: octave-dev), tested with
# octave-cli (Debian: octave, or octave-cli...). MATLAB: see docs/embedding.md
# (mex with the include and library folders pkg-config gives).
# The gateway's source and the .m example are installed whether or not
# Octave is here: MATLAB users build them with their own mex
# (docs/embedding.md section 9).
install(FILES gyrowec_mex.c gyrowec_paper_case.m DESTINATION "${CMAKE_INSTALL_DATADIR}/gyrowec/matlab")
find_program(GW_MKOCTFILE mkoctfile)
find_program(GW_OCTAVE_CLI NAMES octave-cli octave)
if(GW_SANITIZE)
  message(STATUS "Octave MEX: GW_SANITIZE: gateway not built (Octave cannot load an ASan library); "
                 "source installed to share/gyrowec/matlab")
  return()
endif()
if(NOT GW_MKOCTFILE)
  message(STATUS "Octave MEX: mkoctfile not found (Debian: apt-get install octave-dev): gateway not built; "
                 "source installed to share/gyrowec/matlab")
  return()
endif()
set(_mex "${CMAKE_CURRENT_BINARY_DIR}/gyrowec_mex.mex")
# The flags of the by-hand build of docs/embedding.md section 9 (no -D): the
# gateway detects the v0.3 body parity from the headers itself, so the test
# below covers what an installed-library user builds.
add_custom_command(OUTPUT "${_mex}"
  COMMAND "${GW_MKOCTFILE}" --mex "-I${CMAKE_SOURCE_DIR}/include"
          -o "${_mex}" "${CMAKE_CURRENT_SOURCE_DIR}/gyrowec_mex.c"
          "-L$<TARGET_FILE_DIR:gyrowec>" -lgyrowec "-Wl,-rpath,$<TARGET_FILE_DIR:gyrowec>"
  DEPENDS gyrowec "${CMAKE_CURRENT_SOURCE_DIR}/gyrowec_mex.c"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "mkoctfile --mex gyrowec_mex.c")
add_custom_target(gyrowec_mex ALL DEPENDS "${_mex}")
set(GW_OCTAVE_MEX_BUILT TRUE CACHE INTERNAL "the Octave MEX gateway is built")
if(GW_OCTAVE_CLI)
  message(STATUS "Octave MEX: ${GW_MKOCTFILE}: gateway gyrowec_mex.mex ON, test matlab_octave with ${GW_OCTAVE_CLI}")
else()
  message(STATUS "Octave MEX: ${GW_MKOCTFILE}: gateway gyrowec_mex.mex ON (octave-cli not found: no test)")
endif()

if(GW_BUILD_TESTS AND GW_OCTAVE_CLI)
  set(_env "OPENBLAS_NUM_THREADS=1")
  if(TARGET auv_paper)
    list(APPEND _env "GW_AUV_PAPER=$<TARGET_FILE:auv_paper>")
  endif()
  add_test(NAME matlab_octave
    COMMAND "${GW_OCTAVE_CLI}" --no-gui --no-window-system --norc --quiet
            --eval "addpath('${CMAKE_CURRENT_BINARY_DIR}'); addpath('${CMAKE_CURRENT_SOURCE_DIR}'); test_gyrowec();")
  set_tests_properties(matlab_octave PROPERTIES LABELS matlab ENVIRONMENT "${_env}" TIMEOUT 600)
elseif(GW_BUILD_TESTS)
  message(STATUS "octave-cli not found: the matlab_octave test is not registered")
endif()
