# SPDX-License-Identifier: BSD-3-Clause
# The gyrowec Python package (ctypes + numpy, no compiler at install):
# installed by `cmake --install` into GW_PYTHON_INSTALL_DIR under the prefix,
# usable from the source tree with GYROWEC_LIBRARY (or GYROWEC_BUILD_DIR) set.
# Tests run /usr/bin/python3 (Debian's, which has python3-numpy; a `python3`
# earlier on PATH, e.g. pyenv's, may lack numpy).
set(GW_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/site-packages" CACHE STRING
    "Where cmake --install puts the gyrowec Python package (relative to the prefix)")
set(GW_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with numpy used by the Python tests")

# _install.py: where the installed package finds libgyrowec, relative to itself
if(IS_ABSOLUTE "${GW_PYTHON_INSTALL_DIR}")
  set(_gw_pkg "${GW_PYTHON_INSTALL_DIR}/gyrowec")
else()
  set(_gw_pkg "${CMAKE_INSTALL_PREFIX}/${GW_PYTHON_INSTALL_DIR}/gyrowec")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(_gw_libdir "${CMAKE_INSTALL_LIBDIR}")
else()
  set(_gw_libdir "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
endif()
file(RELATIVE_PATH GW_PY_LIBRARY "${_gw_pkg}" "${_gw_libdir}/libgyrowec.so.${PROJECT_VERSION_MAJOR}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/_install.py"
  "# SPDX-License-Identifier: BSD-3-Clause\n# Written by cmake --install: libgyrowec relative to this package.\nLIBRARY = \"${GW_PY_LIBRARY}\"\n")
install(DIRECTORY gyrowec DESTINATION "${GW_PYTHON_INSTALL_DIR}" FILES_MATCHING PATTERN "*.py"
        PATTERN "__pycache__" EXCLUDE)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/_install.py" DESTINATION "${GW_PYTHON_INSTALL_DIR}/gyrowec")
install(FILES examples/auv_paper.py DESTINATION "${CMAKE_INSTALL_DOCDIR}/python-examples")

if(NOT GW_BUILD_TESTS)
  return()
endif()
# the binding-generator macro of common.h (cffi's cdef reads attribute-free headers)
add_test(NAME bind_no_api_attributes
  COMMAND sh "${CMAKE_SOURCE_DIR}/bindings/check_no_api_attributes.sh" "${CMAKE_C_COMPILER}" "${CMAKE_SOURCE_DIR}/include")
set_tests_properties(bind_no_api_attributes PROPERTIES LABELS "bind;python")
if(GW_SANITIZE)
  # an ASan-instrumented libgyrowec cannot be loaded into an uninstrumented python3
  message(STATUS "GW_SANITIZE: Python tests not registered (python3 cannot load an ASan library)")
  return()
endif()
set(_gw_have_numpy FALSE)
if(EXISTS "${GW_PYTHON}")
  execute_process(COMMAND "${GW_PYTHON}" -c "import numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(_gw_have_numpy TRUE)
  endif()
endif()
if(NOT _gw_have_numpy)
  message(STATUS "${GW_PYTHON} with numpy not found: Python tests skipped (Debian: apt-get install python3-numpy)")
  return()
endif()
set(_env
  "GYROWEC_LIBRARY=$<TARGET_FILE:gyrowec>"
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "GYROWEC_INCLUDE_DIR=${CMAKE_SOURCE_DIR}/include"
  "GW_DATA_DIR=${GW_DATA_DIR}"
  "GW_TMP_DIR=${CMAKE_CURRENT_BINARY_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "OPENBLAS_NUM_THREADS=1")
if(TARGET auv_paper)
  list(APPEND _env "GW_AUV_PAPER=$<TARGET_FILE:auv_paper>")
endif()
# the C side of the bit-for-bit tests (tests/test_bitwise.py)
add_executable(gw_py_driver tests/gw_py_driver.c)
target_link_libraries(gw_py_driver PRIVATE gyrowec m)
list(APPEND _env "GW_TEST_C_DRIVER=$<TARGET_FILE:gw_py_driver>")
add_test(NAME python_unittest
  COMMAND "${GW_PYTHON}" -m unittest discover -s "${CMAKE_CURRENT_SOURCE_DIR}/tests" -v)
set_tests_properties(python_unittest PROPERTIES LABELS python ENVIRONMENT "${_env}" TIMEOUT 600)

# every python block of the Python guide runs as written, in order (77: shared data absent)
add_test(NAME python_doc_blocks
  COMMAND "${GW_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/tests/run_doc_blocks.py" "${CMAKE_SOURCE_DIR}/docs/python.md"
          "${CMAKE_SOURCE_DIR}")
set_tests_properties(python_doc_blocks PROPERTIES LABELS "python;docs" ENVIRONMENT "${_env}" TIMEOUT 600
                     SKIP_RETURN_CODE 77)

# The installed package finds the installed library by itself.
set(_gw_pyinst "${CMAKE_CURRENT_BINARY_DIR}/install_check")
add_test(NAME python_install
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/tests/install_check.sh" "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}"
          "${_gw_pyinst}" "${GW_PYTHON_INSTALL_DIR}" "${GW_PYTHON}")
set_tests_properties(python_install PROPERTIES LABELS python TIMEOUT 600)

# pip: a wheel with the built library bundled, installed into a fresh venv
# (system site packages for numpy), the package's tests run there; and
# `pip install --no-build-isolation` of the source tree (offline).
add_test(NAME python_wheel
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/tests/wheel_check.sh" "${GW_PYTHON}" "${CMAKE_SOURCE_DIR}"
          "$<TARGET_FILE:gyrowec>" "${CMAKE_CURRENT_BINARY_DIR}/wheel_check")
# (the same environment as python_unittest: the script unsets PYTHONPATH and GYROWEC_LIBRARY)
set_tests_properties(python_wheel PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT "${_env}")
