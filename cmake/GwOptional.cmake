# Optional parts of the build (MPI, NetCDF): each one is probed before it is
# used and switches itself off, with a message, when it is absent OR only
# half installed (e.g. OpenMPI's runtime `openmpi-bin` without
# `libopenmpi-dev`: the mpicc wrapper exists but mpi.h and libmpi.so do not,
# and a bare find_package(MPI) then aborts the configure inside FindMPI's
# try_compile). The configure never fails because of an optional part.
#
# Results: MPI_C_FOUND (and MPI::MPI_C, MPIEXEC_EXECUTABLE) and NETCDF_FOUND
# (and PkgConfig::NETCDF), as find_package / pkg_check_modules set them.

# Compile and link a one-line program: `cc_cmd probe.c -o probe link_flags`;
# sets ${out} TRUE/FALSE and ${out}_LOG to the compiler's first line.
function(_gw_probe_compile out dir src cc_cmd link_flags)
  file(MAKE_DIRECTORY "${dir}")
  file(WRITE "${dir}/probe.c" "${src}")
  execute_process(COMMAND ${cc_cmd} probe.c -o probe ${link_flags}
                  WORKING_DIRECTORY "${dir}" RESULT_VARIABLE _rc
                  OUTPUT_VARIABLE _o ERROR_VARIABLE _e TIMEOUT 60)
  if(_rc STREQUAL "0")
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
    string(REGEX REPLACE "\n.*" "" _e "${_e}${_o}")
    set(${out}_LOG "${_e}" PARENT_SCOPE)
  endif()
endfunction()

macro(gw_probe_mpi)
  set(MPI_C_FOUND FALSE)
  if(MPI_C_COMPILER)
    set(_gw_mpicc "${MPI_C_COMPILER}")
  else()
    find_program(GW_MPICC NAMES mpicc mpicc.openmpi mpicc.mpich
                 DOC "MPI C compiler wrapper probed before find_package(MPI)")
    set(_gw_mpicc "${GW_MPICC}")
  endif()
  if(NOT _gw_mpicc)
    message(STATUS "MPI: no mpicc found: MPI sweep example and test OFF "
                   "(install libopenmpi-dev openmpi-bin to build them)")
  else()
    _gw_probe_compile(_gw_mpi_ok "${CMAKE_BINARY_DIR}/CMakeFiles/gw_probe_mpi"
      "#include <mpi.h>\nint main(int argc, char **argv) { MPI_Init(&argc, &argv); MPI_Finalize(); return 0; }\n"
      "${_gw_mpicc}" "")
    if(NOT _gw_mpi_ok)
      message(STATUS "MPI: ${_gw_mpicc} cannot build an MPI program (${_gw_mpi_ok_LOG}): "
                     "half-installed MPI (runtime without libopenmpi-dev?): MPI sweep example and test OFF")
    else()
      set(MPI_C_COMPILER "${_gw_mpicc}" CACHE FILEPATH "MPI C compiler wrapper")
      find_package(MPI COMPONENTS C)
      if(NOT MPI_C_FOUND)
        message(STATUS "MPI: FindMPI did not accept ${_gw_mpicc}: MPI sweep example and test OFF")
      elseif(NOT MPIEXEC_EXECUTABLE)
        message(STATUS "MPI: no mpiexec: the MPI example is built, the MPI test is OFF")
      else()
        message(STATUS "MPI: ${_gw_mpicc}: MPI sweep example and test ON")
      endif()
    endif()
  endif()
endmacro()

macro(gw_probe_netcdf)
  pkg_check_modules(NETCDF QUIET IMPORTED_TARGET netcdf)
  if(NOT NETCDF_FOUND)
    message(STATUS "NetCDF: netcdf.pc not found: Capytaine NetCDF reader OFF "
                   "(gw_hydro_load reports GW_EUNSUPPORTED; install libnetcdf-dev)")
  else()
    # netcdf.pc can be present while netcdf.h or libnetcdf.so is not.
    # (and an imported target naming a missing include dir is a configure error)
    set(_gw_nc_cmd "${CMAKE_C_COMPILER}")
    set(_gw_nc_missing "")
    foreach(_d IN LISTS NETCDF_INCLUDE_DIRS)
      list(APPEND _gw_nc_cmd "-I${_d}")
      if(NOT IS_DIRECTORY "${_d}")
        set(_gw_nc_missing "${_d}")
      endif()
    endforeach()
    if(_gw_nc_missing)
      set(_gw_nc_ok FALSE)
      set(_gw_nc_ok_LOG "include directory ${_gw_nc_missing} does not exist")
    else()
      _gw_probe_compile(_gw_nc_ok "${CMAKE_BINARY_DIR}/CMakeFiles/gw_probe_netcdf"
      "#include <netcdf.h>\nint main(void) { int id; return nc_open(\"x\", NC_NOWRITE, &id) == NC_NOERR; }\n"
        "${_gw_nc_cmd}" "${NETCDF_LDFLAGS}")
    endif()
    if(NOT _gw_nc_ok)
      message(STATUS "NetCDF: netcdf.pc found but a NetCDF program does not build (${_gw_nc_ok_LOG}): "
                     "half-installed NetCDF: Capytaine NetCDF reader OFF")
      set(NETCDF_FOUND FALSE)
      set(NETCDF_LINK_LIBRARIES "")
    else()
      message(STATUS "NetCDF: ${NETCDF_VERSION}: Capytaine NetCDF reader ON")
    endif()
  endif()
endmacro()
