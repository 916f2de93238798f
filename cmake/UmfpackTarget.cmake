# UMFPACK as an imported target. SuiteSparse >= 7 ships a CMake config; Debian bookworm's 5.12 does not,
# so fall back to finding the header and libraries by hand.
find_package(SuiteSparse CONFIG QUIET)
# CHOLMOD is linked too: the journal solver's optional film-block factorisation
# (JournalOptions::factorization, bearing_fd/reynolds_fv.cpp).
if(TARGET SuiteSparse::UMFPACK AND TARGET SuiteSparse::CHOLMOD)
  add_library(UMFPACK::UMFPACK INTERFACE IMPORTED)
  set_target_properties(UMFPACK::UMFPACK PROPERTIES INTERFACE_LINK_LIBRARIES "SuiteSparse::UMFPACK;SuiteSparse::CHOLMOD")
  return()
endif()
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_package(BLAS REQUIRED)
add_library(UMFPACK::UMFPACK UNKNOWN IMPORTED)
set(_umf_deps ${CHOLMOD_LIBRARY} ${AMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} ${BLAS_LIBRARIES})
set_target_properties(UMFPACK::UMFPACK PROPERTIES
  IMPORTED_LOCATION "${UMFPACK_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${UMFPACK_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${_umf_deps}")
message(STATUS "UMFPACK: ${UMFPACK_LIBRARY} (headers ${UMFPACK_INCLUDE_DIR})")
