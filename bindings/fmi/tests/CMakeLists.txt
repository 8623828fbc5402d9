# SPDX-License-Identifier: BSD-3-Clause
# Tests of gyrowec_gyro_wec.fmu (label fmi): unpack the .fmu, then the C
# importer, the exported-symbol check and the modelDescription.xml check.
set(_dir "${CMAKE_CURRENT_BINARY_DIR}/unpacked")
add_test(NAME fmi_unpack
  COMMAND ${CMAKE_COMMAND} -DFMU=${GW_FMU_FILE} -DDIR=${_dir} -P "${CMAKE_CURRENT_SOURCE_DIR}/unpack.cmake")
set_tests_properties(fmi_unpack PROPERTIES FIXTURES_SETUP gw_fmu LABELS fmi)

add_executable(test_fmi_import test_fmi_import.c)
target_compile_options(test_fmi_import PRIVATE ${GW_WARNINGS})
target_include_directories(test_fmi_import PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(test_fmi_import PRIVATE gw_test_support gyrowec_static ${CMAKE_DL_LIBS} m)
target_link_options(test_fmi_import PRIVATE
  "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free")
add_dependencies(test_fmi_import gyrowec_gyro_wec_fmu)
add_test(NAME test_fmi_import COMMAND test_fmi_import)
set_tests_properties(test_fmi_import PROPERTIES FIXTURES_REQUIRED gw_fmu LABELS fmi
  ENVIRONMENT "GW_FMU_DIR=${_dir}" TIMEOUT 300)

add_test(NAME fmi_symbols
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh" "${_dir}/binaries/linux64/gyrowec_gyro_wec.so")
set_tests_properties(fmi_symbols PROPERTIES FIXTURES_REQUIRED gw_fmu LABELS fmi)

find_program(GW_XMLLINT xmllint)
find_program(GW_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GW_XMLLINT AND GW_SYSTEM_PYTHON3)
  add_test(NAME fmi_model_description
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_model_description.sh" "${GW_XMLLINT}" "${GW_SYSTEM_PYTHON3}"
            "${CMAKE_CURRENT_SOURCE_DIR}/check_model_description.py" "${_dir}/modelDescription.xml")
  set_tests_properties(fmi_model_description PROPERTIES FIXTURES_REQUIRED gw_fmu LABELS fmi)
else()
  message(STATUS "xmllint or /usr/bin/python3 not found: fmi_model_description test skipped")
endif()

# gyrowec_body.fmu: unpack, the importer against gw_body_sim, symbols, modelDescription.xml
set(_bdir "${CMAKE_CURRENT_BINARY_DIR}/unpacked_body")
add_test(NAME fmi_body_unpack
  COMMAND ${CMAKE_COMMAND} -DFMU=${GW_BODY_FMU_FILE} -DDIR=${_bdir} -DMODEL=gyrowec_body
          -DRESOURCE=radiation_body_test.csv -P "${CMAKE_CURRENT_SOURCE_DIR}/unpack.cmake")
set_tests_properties(fmi_body_unpack PROPERTIES FIXTURES_SETUP gw_body_fmu LABELS fmi)

add_executable(test_fmi_body_import test_fmi_body_import.c)
target_compile_options(test_fmi_body_import PRIVATE ${GW_WARNINGS})
target_include_directories(test_fmi_body_import PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_compile_definitions(test_fmi_body_import PRIVATE ${GW_BODY_FMU_DEFS})
target_link_libraries(test_fmi_body_import PRIVATE gw_test_support gyrowec_static ${CMAKE_DL_LIBS} m)
target_link_options(test_fmi_body_import PRIVATE
  "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free")
add_dependencies(test_fmi_body_import gyrowec_body_fmu)
add_test(NAME test_fmi_body_import COMMAND test_fmi_body_import)
set_tests_properties(test_fmi_body_import PROPERTIES FIXTURES_REQUIRED gw_body_fmu LABELS fmi
  ENVIRONMENT "GW_FMU_DIR=${_bdir}" TIMEOUT 300)

add_test(NAME fmi_body_symbols
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh" "${_bdir}/binaries/linux64/gyrowec_body.so")
set_tests_properties(fmi_body_symbols PROPERTIES FIXTURES_REQUIRED gw_body_fmu LABELS fmi)

if(GW_XMLLINT AND GW_SYSTEM_PYTHON3)
  add_test(NAME fmi_body_model_description
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_model_description.sh" "${GW_XMLLINT}" "${GW_SYSTEM_PYTHON3}"
            "${CMAKE_CURRENT_SOURCE_DIR}/check_model_description.py" "${_bdir}/modelDescription.xml")
  set_tests_properties(fmi_body_model_description PROPERTIES FIXTURES_REQUIRED gw_body_fmu LABELS fmi)
endif()
