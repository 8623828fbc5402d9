# SPDX-License-Identifier: BSD-3-Clause
# gyrowec_gyro_wec.fmu: FMI 2.0 co-simulation FMU of the pitch-only vehicle
# (docs/embedding.md). The binary links gyrowec's runtime objects in and
# exports only fmi2* (fmu.map); modelDescription.xml is written from the same
# variable table (fmu_vars.h) by gen_model_description.
if(WIN32)
  set(_gw_fmu_platform win64)
elseif(APPLE)
  set(_gw_fmu_platform darwin64)
elseif(CMAKE_SIZEOF_VOID_P EQUAL 8)
  set(_gw_fmu_platform linux64)
else()
  set(_gw_fmu_platform linux32)
endif()

# GUID: derived from the variable table, so it changes when the interface does.
file(MD5 "${CMAKE_CURRENT_SOURCE_DIR}/fmu_vars.h" _md5)
string(SUBSTRING "${_md5}" 0 8 _g1)
string(SUBSTRING "${_md5}" 8 4 _g2)
string(SUBSTRING "${_md5}" 12 4 _g3)
string(SUBSTRING "${_md5}" 16 4 _g4)
string(SUBSTRING "${_md5}" 20 12 _g5)
set(GW_FMU_GUID "{${_g1}-${_g2}-${_g3}-${_g4}-${_g5}}")

set(GW_FMU_STAGE "${CMAKE_CURRENT_BINARY_DIR}/gyrowec_gyro_wec")
set(GW_FMU_FILE "${CMAKE_BINARY_DIR}/gyrowec_gyro_wec.fmu")
set(GW_FMU_STAGE "${GW_FMU_STAGE}" PARENT_SCOPE)
set(GW_FMU_FILE "${GW_FMU_FILE}" PARENT_SCOPE)

add_library(gyrowec_gyro_wec MODULE gyrowec_fmu.c fmu_common.c "${CMAKE_SOURCE_DIR}/lib/io/file_io.c"
  $<TARGET_OBJECTS:gyrowec_runtime>)
target_include_directories(gyrowec_gyro_wec PRIVATE "${CMAKE_SOURCE_DIR}/include" "${CMAKE_SOURCE_DIR}/lib")
target_compile_definitions(gyrowec_gyro_wec PRIVATE GW_FMU_GUID="${GW_FMU_GUID}" _POSIX_C_SOURCE=200809L)
target_compile_options(gyrowec_gyro_wec PRIVATE ${GW_WARNINGS})
target_link_libraries(gyrowec_gyro_wec PRIVATE m)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE AND NOT WIN32)
  # GNU ld / lld: export fmi2* only (elsewhere the hidden default visibility
  # leaves the FMI2_EXPORT functions and gyrowec's GW_API ones visible)
  target_link_options(gyrowec_gyro_wec PRIVATE
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmu.map" "LINKER:--no-undefined")
endif()
set_target_properties(gyrowec_gyro_wec PROPERTIES PREFIX "" OUTPUT_NAME gyrowec_gyro_wec
  LIBRARY_OUTPUT_DIRECTORY "${GW_FMU_STAGE}/binaries/${_gw_fmu_platform}"
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fmu.map")

add_executable(gw_fmu_gen_model_description gen_model_description.c)
target_compile_options(gw_fmu_gen_model_description PRIVATE ${GW_WARNINGS})

add_custom_command(OUTPUT "${GW_FMU_STAGE}/modelDescription.xml"
  COMMAND gw_fmu_gen_model_description "${GW_FMU_STAGE}/modelDescription.xml" "${GW_FMU_GUID}" "${PROJECT_VERSION}"
  DEPENDS gw_fmu_gen_model_description "${CMAKE_CURRENT_SOURCE_DIR}/fmu_vars.h" "${CMAKE_CURRENT_SOURCE_DIR}/md_writer.h"
  COMMENT "modelDescription.xml of gyrowec_gyro_wec.fmu")
add_custom_command(OUTPUT "${GW_FMU_FILE}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${GW_FMU_STAGE}/resources"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/resources/radiation_paper.csv" "${GW_FMU_STAGE}/resources/"
  COMMAND ${CMAKE_COMMAND} -E rm -f "${GW_FMU_FILE}"
  COMMAND ${CMAKE_COMMAND} -E tar cf "${GW_FMU_FILE}" --format=zip modelDescription.xml binaries resources
  WORKING_DIRECTORY "${GW_FMU_STAGE}"
  DEPENDS gyrowec_gyro_wec "${GW_FMU_STAGE}/modelDescription.xml" "${CMAKE_CURRENT_SOURCE_DIR}/resources/radiation_paper.csv"
  COMMENT "Packing gyrowec_gyro_wec.fmu")
add_custom_target(gyrowec_gyro_wec_fmu ALL DEPENDS "${GW_FMU_FILE}")

install(FILES "${GW_FMU_FILE}" DESTINATION "${CMAKE_INSTALL_DATADIR}/gyrowec/fmu" OPTIONAL)

# gyrowec_body.fmu: the six-DOF body with up to GW_MAX_UNITS gyro units
# (docs/embedding.md section 7.1); the same glue (fmu_common.c), its own
# variable enumeration (body_vars.h) and modelDescription.xml writer.
# v0.3 body feature parity (API.md "v0.3 additions": per-unit losses, end
# stops, commanded torque, electrical power): the body FMU's variables for
# them exist when the library's body.h declares the functions.
file(STRINGS "${CMAKE_SOURCE_DIR}/include/gyrowec/body.h" _gw_body_parity REGEX "gw_body_sim_set_losses")
if(_gw_body_parity)
  set(GW_BODY_FMU_DEFS GWB_BODY_PARITY=1)
  set(_parity "-parity")
else()
  set(GW_BODY_FMU_DEFS)
  set(_parity "")
endif()
set(GW_BODY_FMU_DEFS "${GW_BODY_FMU_DEFS}" PARENT_SCOPE)
file(MD5 "${CMAKE_CURRENT_SOURCE_DIR}/body_vars.h" _md5)
string(MD5 _md5 "${_md5}${_parity}")
string(SUBSTRING "${_md5}" 0 8 _g1)
string(SUBSTRING "${_md5}" 8 4 _g2)
string(SUBSTRING "${_md5}" 12 4 _g3)
string(SUBSTRING "${_md5}" 16 4 _g4)
string(SUBSTRING "${_md5}" 20 12 _g5)
set(GW_BODY_FMU_GUID "{${_g1}-${_g2}-${_g3}-${_g4}-${_g5}}")
set(GW_BODY_FMU_STAGE "${CMAKE_CURRENT_BINARY_DIR}/gyrowec_body")
set(GW_BODY_FMU_FILE "${CMAKE_BINARY_DIR}/gyrowec_body.fmu")
set(GW_BODY_FMU_STAGE "${GW_BODY_FMU_STAGE}" PARENT_SCOPE)
set(GW_BODY_FMU_FILE "${GW_BODY_FMU_FILE}" PARENT_SCOPE)

add_library(gyrowec_body MODULE gyrowec_body_fmu.c fmu_common.c "${CMAKE_SOURCE_DIR}/lib/io/file_io.c"
  $<TARGET_OBJECTS:gyrowec_runtime>)
target_include_directories(gyrowec_body PRIVATE "${CMAKE_SOURCE_DIR}/include" "${CMAKE_SOURCE_DIR}/lib")
target_compile_definitions(gyrowec_body PRIVATE GW_FMU_GUID="${GW_BODY_FMU_GUID}" _POSIX_C_SOURCE=200809L
  ${GW_BODY_FMU_DEFS})
target_compile_options(gyrowec_body PRIVATE ${GW_WARNINGS})
target_link_libraries(gyrowec_body PRIVATE m)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE AND NOT WIN32)
  target_link_options(gyrowec_body PRIVATE
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmu.map" "LINKER:--no-undefined")
endif()
set_target_properties(gyrowec_body PROPERTIES PREFIX "" OUTPUT_NAME gyrowec_body
  LIBRARY_OUTPUT_DIRECTORY "${GW_BODY_FMU_STAGE}/binaries/${_gw_fmu_platform}"
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fmu.map")

add_executable(gw_fmu_gen_body_model_description gen_body_model_description.c)
target_compile_options(gw_fmu_gen_body_model_description PRIVATE ${GW_WARNINGS})
target_compile_definitions(gw_fmu_gen_body_model_description PRIVATE ${GW_BODY_FMU_DEFS})

add_custom_command(OUTPUT "${GW_BODY_FMU_STAGE}/modelDescription.xml"
  COMMAND gw_fmu_gen_body_model_description "${GW_BODY_FMU_STAGE}/modelDescription.xml" "${GW_BODY_FMU_GUID}" "${PROJECT_VERSION}"
  DEPENDS gw_fmu_gen_body_model_description "${CMAKE_CURRENT_SOURCE_DIR}/body_vars.h" "${CMAKE_CURRENT_SOURCE_DIR}/md_writer.h"
  COMMENT "modelDescription.xml of gyrowec_body.fmu")
add_custom_command(OUTPUT "${GW_BODY_FMU_FILE}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${GW_BODY_FMU_STAGE}/resources"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/resources/radiation_body_test.csv" "${GW_BODY_FMU_STAGE}/resources/"
  COMMAND ${CMAKE_COMMAND} -E rm -f "${GW_BODY_FMU_FILE}"
  COMMAND ${CMAKE_COMMAND} -E tar cf "${GW_BODY_FMU_FILE}" --format=zip modelDescription.xml binaries resources
  WORKING_DIRECTORY "${GW_BODY_FMU_STAGE}"
  DEPENDS gyrowec_body "${GW_BODY_FMU_STAGE}/modelDescription.xml" "${CMAKE_CURRENT_SOURCE_DIR}/resources/radiation_body_test.csv"
  COMMENT "Packing gyrowec_body.fmu")
add_custom_target(gyrowec_body_fmu ALL DEPENDS "${GW_BODY_FMU_FILE}")

install(FILES "${GW_BODY_FMU_FILE}" DESTINATION "${CMAKE_INSTALL_DATADIR}/gyrowec/fmu" OPTIONAL)

if(GW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
