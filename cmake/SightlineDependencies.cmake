# Every third-party library comes from Debian 12's packages (see README).
find_package(Threads REQUIRED)
# OpenMesh first: CGAL ships a FindOpenMesh module that would shadow OpenMesh's own config.
find_package(OpenMesh CONFIG REQUIRED)
find_package(CGAL CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
# tinygltf (libtinygltf-dev), the glTF 2.0 parser of mesh/read_gltf.cpp: found by its config for
# the version check and include path, but only the header is used. Debian's libtinygltf.so is
# built with stb_image and its own file access, so mesh/tinygltf_impl.cpp compiles the
# implementation with images and file access off (mesh/tinygltf_p.hpp) instead of linking it.
find_package(TinyGLTF 2.7 CONFIG REQUIRED)
get_target_property(SIGHTLINE_TINYGLTF_INCLUDE TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
add_library(sightline_tinygltf_headers INTERFACE)
if(NOT SIGHTLINE_TINYGLTF_INCLUDE IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
  # Not for /usr/include: -isystem on a default directory breaks libstdc++'s #include_next.
  target_include_directories(sightline_tinygltf_headers SYSTEM INTERFACE ${SIGHTLINE_TINYGLTF_INCLUDE})
endif()

# Debian's OpenImageIO CMake target names a missing /usr/include/opencv4; pkg-config is clean.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# OpenEXR (libopenexr-dev) for .exr files: it loads in milliseconds, where OpenImageIO's libraries
# take half a second, so only the image I/O module links OpenImageIO (raster/image_io_module_p.hpp).
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
# GMP: the test oracles (exact rationals); CGAL uses it too.
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmpxx gmp)
# FFTW 3: the spectra of `sightline aliasing` (app/aliasing/spectrum.cpp only).
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)

# MPI (libopenmpi-dev), for `sightline survey` across processes (app/survey_mpi.cpp only; the
# library never links it). On by default when found; without it the survey runs on local threads.
# The C API from C++ (the project enables no C compiler): MPI_CXX_SKIP_MPICXX leaves out the
# deprecated C++ bindings and their library.
set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "Use the MPI C API only")
find_package(MPI COMPONENTS CXX QUIET)
option(SIGHTLINE_MPI "Build the MPI transport of sightline survey" ${MPI_CXX_FOUND})
if(SIGHTLINE_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SIGHTLINE_MPI is on but no MPI was found (install libopenmpi-dev, or -DSIGHTLINE_MPI=OFF)")
elseif(NOT SIGHTLINE_MPI)
  message(STATUS "sightline survey without MPI (SIGHTLINE_MPI is off or no MPI was found): install libopenmpi-dev (and openmpi-bin) to run surveys "
                 "across processes with mpirun")
endif()

if(SIGHTLINE_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(SIGHTLINE_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()
