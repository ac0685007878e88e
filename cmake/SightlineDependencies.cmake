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
