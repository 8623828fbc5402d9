# gyrowec: gyroscopic wave energy converter library.
# Two object libraries kept apart by the build: the runtime tier (libm only:
# common cummins gyro pto wave sim) and the host tier (hydro radfit ...:
# LAPACKE/CBLAS, stdio, heap). Both go into libgyrowec (shared + static).
cmake_minimum_required(VERSION 3.25)

# ---- version: the header is the single source --------------------------------
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/gyrowec/version.h" _gw_vlines
     REGEX "^#define GW_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "GW_VERSION_${_part} +([0-9]+)" _m "${_gw_vlines}")
  if(NOT _m)
    message(FATAL_ERROR "cannot parse GW_VERSION_${_part} from include/gyrowec/version.h")
  endif()
  set(_gw_${_part} "${CMAKE_MATCH_1}")
endforeach()

project(gyrowec VERSION ${_gw_MAJOR}.${_gw_MINOR}.${_gw_PATCH}
        DESCRIPTION "Gyroscopic wave energy converter modelling, identification and control"
        LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(GW_BUILD_TESTS "Build the cmocka tests" ON)
option(GW_BUILD_EXAMPLES "Build the examples" ON)
option(GW_BUILD_BENCH "Build the benchmark programs (never run by ctest)" ON)
option(GW_WERROR "Treat warnings as errors" ON)
option(GW_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GW_BUILD_FLOAT "Also build the float runtime tier (libgyrowec_f, gw_real = float)" ON)
set(GW_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Shared test data (BEM files); tests skip visibly when it is absent")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(GW_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
# One C dialect: C11 (declarations after statements allowed, used throughout),
# no GNU extensions (C_EXTENSIONS OFF above), and a warning for anything whose
# meaning C2x changes, so the code stays plain C11.
include(CheckCCompilerFlag)
check_c_compiler_flag(-Wc11-c2x-compat GW_HAVE_WC11_C2X_COMPAT)
if(GW_HAVE_WC11_C2X_COMPAT)
  list(APPEND GW_WARNINGS -Wc11-c2x-compat)
endif()
if(GW_WERROR)
  list(APPEND GW_WARNINGS -Werror)
endif()
if(GW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
# Debian has no cblas.pc: libblas exports cblas_* (see docs/user-guide.md).
find_library(GW_BLAS_LIBRARY NAMES blas cblas REQUIRED)
find_package(Threads REQUIRED)
# Optional parts switch themselves off, with a message, when absent or half
# installed (cmake/GwOptional.cmake): the configure never fails on them.
include(cmake/GwOptional.cmake)
option(GW_WITH_MPI "Build the MPI sweep programs and tests (needs libopenmpi-dev openmpi-bin)" ON)
set(MPI_C_FOUND FALSE)
if(GW_WITH_MPI)
  gw_probe_mpi()
else()
  message(STATUS "MPI: GW_WITH_MPI=OFF: MPI sweep example and test OFF")
endif()
option(GW_WITH_NETCDF "Read Capytaine NetCDF files (needs libnetcdf-dev)" ON)
set(NETCDF_FOUND FALSE)
if(GW_WITH_NETCDF)
  gw_probe_netcdf()
else()
  message(STATUS "NetCDF: GW_WITH_NETCDF=OFF: Capytaine NetCDF reader OFF")
endif()
# ---- HDF5: WEC-Sim BEMIO .h5 files (issue 11, optional) -------------------
# Off with a message when libhdf5-dev is absent or half-installed (a .pc
# without a usable hdf5.h); GW_HDF5_BUILT records the outcome for CI.
option(GW_WITH_HDF5 "Read WEC-Sim BEMIO .h5 files (needs libhdf5-dev)" ON)
set(GW_HDF5_BUILT OFF CACHE INTERNAL "BEMIO .h5 reader built")
if(GW_WITH_HDF5)
  pkg_check_modules(HDF5 IMPORTED_TARGET hdf5)
  if(HDF5_FOUND)
    include(CheckIncludeFile)
    set(CMAKE_REQUIRED_INCLUDES ${HDF5_INCLUDE_DIRS})
    check_include_file(hdf5.h GW_HDF5_HEADER_OK)
    unset(CMAKE_REQUIRED_INCLUDES)
    if(GW_HDF5_HEADER_OK)
      set(GW_HDF5_BUILT ON CACHE INTERNAL "BEMIO .h5 reader built")
    else()
      message(STATUS "HDF5: pkg-config finds it but hdf5.h is not usable: BEMIO .h5 reading is off")
    endif()
  else()
    message(STATUS "HDF5 not found (install libhdf5-dev): BEMIO .h5 reading is off")
  endif()
endif()
# ---- end HDF5 ----------------------------------------------------------------

# NLopt (Debian libnlopt-dev) for the design optimiser; without it the
# gw_design_* optimisers return GW_EUNSUP (the scatter reader still works).
option(GW_WITH_NLOPT "Optimise designs with NLopt (needs libnlopt-dev)" ON)
if(GW_WITH_NLOPT)
  pkg_check_modules(NLOPT IMPORTED_TARGET nlopt)
  if(NOT NLOPT_FOUND)
    message(STATUS "NLopt not found (apt-get install libnlopt-dev): gw_design_optimize returns GW_EUNSUP")
  endif()
endif()

# ---- sources -------------------------------------------------------------
set(GW_RUNTIME_MODULES common cummins gyro pto wave engine sim control body)
set(GW_HOST_MODULES io hydro radfit sea analysis sweep bind design)
set(GW_RUNTIME_SOURCES)
foreach(m IN LISTS GW_RUNTIME_MODULES)
  file(GLOB _s CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lib/${m}/*.c")
  list(APPEND GW_RUNTIME_SOURCES ${_s})
endforeach()
set(GW_HOST_SOURCES)
foreach(m IN LISTS GW_HOST_MODULES)
  file(GLOB _s CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lib/${m}/*.c")
  list(APPEND GW_HOST_SOURCES ${_s})
endforeach()

# Runtime tier: libm only. GW_BUILDING_RUNTIME makes host headers #error.
add_library(gyrowec_runtime OBJECT ${GW_RUNTIME_SOURCES})
target_include_directories(gyrowec_runtime PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/lib")
target_compile_definitions(gyrowec_runtime PRIVATE GW_BUILDING_LIBRARY GW_BUILDING_RUNTIME)
target_compile_options(gyrowec_runtime PRIVATE ${GW_WARNINGS} -Wdouble-promotion)

# Host tier: may use LAPACKE/CBLAS, stdio and the heap.
add_library(gyrowec_host OBJECT ${GW_HOST_SOURCES})
target_include_directories(gyrowec_host PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/lib")
target_compile_definitions(gyrowec_host PRIVATE GW_BUILDING_LIBRARY _POSIX_C_SOURCE=200809L)
target_compile_options(gyrowec_host PRIVATE ${GW_WARNINGS})
target_link_libraries(gyrowec_host PRIVATE PkgConfig::LAPACKE Threads::Threads)
if(NETCDF_FOUND)
  target_compile_definitions(gyrowec_host PRIVATE GW_HAVE_NETCDF=1)
  target_link_libraries(gyrowec_host PRIVATE PkgConfig::NETCDF)
endif()
if(GW_HDF5_BUILT) # BEMIO .h5
  target_compile_definitions(gyrowec_host PRIVATE GW_HAVE_HDF5=1)
  target_link_libraries(gyrowec_host PRIVATE PkgConfig::HDF5)
endif()
if(NLOPT_FOUND)
  target_compile_definitions(gyrowec_host PRIVATE GW_HAVE_NLOPT=1)
  target_link_libraries(gyrowec_host PRIVATE PkgConfig::NLOPT)
endif()

set(GW_PUBLIC_INCLUDE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")

add_library(gyrowec SHARED $<TARGET_OBJECTS:gyrowec_runtime> $<TARGET_OBJECTS:gyrowec_host>)
target_include_directories(gyrowec PUBLIC ${GW_PUBLIC_INCLUDE})
target_link_libraries(gyrowec PRIVATE PkgConfig::LAPACKE ${GW_BLAS_LIBRARY} Threads::Threads m)
if(NETCDF_FOUND)
  target_link_libraries(gyrowec PRIVATE PkgConfig::NETCDF)
endif()
if(GW_HDF5_BUILT) # BEMIO .h5
  target_link_libraries(gyrowec PRIVATE PkgConfig::HDF5)
endif()
if(NLOPT_FOUND)
  target_link_libraries(gyrowec PRIVATE PkgConfig::NLOPT)
endif()
set_target_properties(gyrowec PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME gyrowec)
target_link_options(gyrowec PRIVATE "LINKER:--no-undefined")

add_library(gyrowec_static STATIC $<TARGET_OBJECTS:gyrowec_runtime> $<TARGET_OBJECTS:gyrowec_host>)
target_include_directories(gyrowec_static PUBLIC ${GW_PUBLIC_INCLUDE})
set(GW_HDF5_STATIC_LIBS)
if(GW_HDF5_BUILT) # BEMIO .h5
  set(GW_HDF5_STATIC_LIBS ${HDF5_LINK_LIBRARIES})
endif()
target_link_libraries(gyrowec_static INTERFACE ${LAPACKE_LINK_LIBRARIES} ${NETCDF_LINK_LIBRARIES} ${GW_HDF5_STATIC_LIBS} ${NLOPT_LINK_LIBRARIES} blas Threads::Threads m)
set_target_properties(gyrowec_static PROPERTIES OUTPUT_NAME gyrowec EXPORT_NAME gyrowec_static)

add_library(gyrowec::gyrowec ALIAS gyrowec)
add_library(gyrowec::gyrowec_static ALIAS gyrowec_static)

# Float runtime (GW_USE_FLOAT): the runtime tier alone, gw_real = float, libm
# only. A different ABI, so a different name: libgyrowec_f / gyrowec_f.pc /
# gyrowec::gyrowec_f. Programs using it must define GW_USE_FLOAT (the targets
# and gyrowec_f.pc do that for them).
set(GW_INSTALL_TARGETS gyrowec gyrowec_static)
if(GW_BUILD_FLOAT)
  add_library(gyrowec_runtime_f OBJECT ${GW_RUNTIME_SOURCES})
  target_include_directories(gyrowec_runtime_f PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/lib")
  target_compile_definitions(gyrowec_runtime_f PRIVATE GW_BUILDING_LIBRARY GW_BUILDING_RUNTIME GW_USE_FLOAT)
  target_compile_options(gyrowec_runtime_f PRIVATE ${GW_WARNINGS} -Wdouble-promotion)

  add_library(gyrowec_f SHARED $<TARGET_OBJECTS:gyrowec_runtime_f>)
  target_include_directories(gyrowec_f PUBLIC ${GW_PUBLIC_INCLUDE})
  target_compile_definitions(gyrowec_f INTERFACE GW_USE_FLOAT)
  target_link_libraries(gyrowec_f PRIVATE m)
  target_link_options(gyrowec_f PRIVATE "LINKER:--no-undefined")
  set_target_properties(gyrowec_f PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME gyrowec_f)

  add_library(gyrowec_f_static STATIC $<TARGET_OBJECTS:gyrowec_runtime_f>)
  target_include_directories(gyrowec_f_static PUBLIC ${GW_PUBLIC_INCLUDE})
  target_compile_definitions(gyrowec_f_static INTERFACE GW_USE_FLOAT)
  target_link_libraries(gyrowec_f_static INTERFACE m)
  set_target_properties(gyrowec_f_static PROPERTIES OUTPUT_NAME gyrowec_f EXPORT_NAME gyrowec_f_static)

  add_library(gyrowec::gyrowec_f ALIAS gyrowec_f)
  add_library(gyrowec::gyrowec_f_static ALIAS gyrowec_f_static)
  list(APPEND GW_INSTALL_TARGETS gyrowec_f gyrowec_f_static)
endif()

# ---- install ---------------------------------------------------------------
install(DIRECTORY include/gyrowec DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(TARGETS ${GW_INSTALL_TARGETS} EXPORT gyrowecTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gyrowecTargets NAMESPACE gyrowec::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gyrowec)
configure_package_config_file(cmake/gyrowecConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/gyrowecConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gyrowec)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/gyrowecConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/gyrowecConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/gyrowecConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gyrowec)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(GW_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _gw_rel "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" _gw_rel "${_gw_rel}")
  set(GW_PC_PREFIX "\${pcfiledir}/${_gw_rel}")
endif()
# The private dependencies go to Libs.private as the linker flags their own
# .pc files give for static linking, not to Requires.private: pkg-config
# --cflags adds the Cflags of Requires.private, which handed HDF5's include
# folders (from netcdf.pc) to every consumer (issue 22). gyrowec's headers
# include none of these libraries' headers.
set(_gw_pc_priv ${LAPACKE_STATIC_LDFLAGS})
if(NETCDF_FOUND)
  list(APPEND _gw_pc_priv ${NETCDF_STATIC_LDFLAGS})
endif()
if(GW_HDF5_BUILT)
  list(APPEND _gw_pc_priv ${HDF5_STATIC_LDFLAGS})
endif()
if(NLOPT_FOUND)
  list(APPEND _gw_pc_priv ${NLOPT_STATIC_LDFLAGS})
endif()
list(APPEND _gw_pc_priv -lblas -lpthread -lm)
list(REMOVE_DUPLICATES _gw_pc_priv)
string(JOIN " " GW_PC_LIBS_PRIVATE ${_gw_pc_priv})
configure_file(pkgconfig/gyrowec.pc.in "${CMAKE_CURRENT_BINARY_DIR}/gyrowec.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/gyrowec.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(GW_BUILD_FLOAT)
  configure_file(pkgconfig/gyrowec_f.pc.in "${CMAKE_CURRENT_BINARY_DIR}/gyrowec_f.pc" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/gyrowec_f.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
install(FILES README.md CHANGELOG.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)

# ---- tests, examples, benchmarks ------------------------------------------------
enable_testing()
if(GW_BUILD_TESTS)
  add_subdirectory(tests)
  # the BEMIO test writes its fixture .h5 with the HDF5 API
  if(GW_HDF5_BUILT AND TARGET test_hydro_bemio)
    target_link_libraries(test_hydro_bemio PRIVATE PkgConfig::HDF5)
    target_compile_definitions(test_hydro_bemio PRIVATE GW_TEST_HAVE_HDF5=1)
  endif()
  # the broken-file corpus also corrupts the layouts of fuzz/seeds
  if(TARGET test_hydro_readers_corpus)
    target_compile_definitions(test_hydro_readers_corpus PRIVATE
      GW_FUZZ_SEEDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds")
  endif()
  # the Capytaine layout test writes its fixtures with libnetcdf
  if(NETCDF_FOUND AND TARGET test_hydro_capytaine)
    target_link_libraries(test_hydro_capytaine PRIVATE PkgConfig::NETCDF)
    target_compile_definitions(test_hydro_capytaine PRIVATE GW_TEST_HAVE_NETCDF=1)
  endif()
endif()
if(GW_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# ---- embedding: FMI co-simulation FMU, Python package, Octave/MATLAB MEX -------
option(GW_BUILD_FMU "Build the FMI 2.0 co-simulation FMU gyrowec_gyro_wec.fmu" ON)
if(GW_BUILD_FMU)
  add_subdirectory(bindings/fmi)
endif()
option(GW_BUILD_PYTHON "Install the gyrowec Python package (ctypes + numpy) and test it" ON)
if(GW_BUILD_PYTHON)
  add_subdirectory(python)
endif()
option(GW_BUILD_OCTAVE "Build the Octave MEX gateway when mkoctfile is found" ON)
if(GW_BUILD_OCTAVE)
  add_subdirectory(bindings/matlab)
endif()
