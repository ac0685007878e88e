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
# GMP: the test oracles (exact rationals); CGAL uses it too.
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmpxx gmp)
# FFTW 3: the spectra of `sightline aliasing` (app/aliasing/spectrum.cpp only).
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)

if(SIGHTLINE_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(SIGHTLINE_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()
