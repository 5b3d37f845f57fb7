cmake_minimum_required(VERSION 3.20)
project(drumroll VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The instruction set: native (the default) is the fastest on the build host, but its binary may
# die with an illegal instruction on another CPU (an AVX-512 build on a node without it); a named
# level such as x86-64-v3 (AVX2, FMA) runs on every CPU that has that level. See README "Building".
set(DRUMROLL_ARCH native CACHE STRING "-march target: native, or a portable level such as x86-64-v3")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=${DRUMROLL_ARCH} -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -march=${DRUMROLL_ARCH} -g -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas -Wno-maybe-uninitialized)  # GCC 12 false positives inside Eigen
# GCC notes that 8-lane vector returns change the calling convention without AVX-512 (a portable
# DRUMROLL_ARCH): every translation unit is compiled for the same target, so it does not apply.
add_compile_options(-Wno-psabi)
# Nothing reads errno after a math call; without this GCC keeps every square root a scalar call
# (to set errno on a negative argument) and will not vectorise a loop that has one.
add_compile_options(-fno-math-errno)
# The library is position-independent so the Python module (cmake/python_module.cmake) links the
# very objects the command line does: the same machine code, so the same results bit for bit.
# Without semantic interposition GCC inlines and propagates across the library's functions as it
# does in an executable (-fPIC alone would treat every global function as replaceable).
add_compile_options(-fno-semantic-interposition)

# Every dependency is a Debian package (scripts/install_deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 of checkpoint entries
find_package(PkgConfig REQUIRED)
# Double-precision Bullet: the plain `bullet` package / find_package(Bullet) is single precision,
# too coarse to resolve micrometre overlaps against a container 0.1 m from the origin.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# MPI (OpenMPI from Debian) spreads sweep cases over ranks; without it a sweep runs on one machine.
find_package(MPI COMPONENTS CXX)

# The build identity (src/restart/build_id.hpp) every checkpoint records: source revision,
# compiler, flags, target and Bullet. The -march target as the compiler resolves it: "native"
# alone would not say which CPU's instructions the binary uses.
string(TOUPPER "${CMAKE_BUILD_TYPE}" DRUMROLL_BUILD_TYPE)
set(DRUMROLL_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${DRUMROLL_BUILD_TYPE}}")
get_directory_property(DRUMROLL_OPTIONS COMPILE_OPTIONS)
foreach(o ${DRUMROLL_OPTIONS} ${OpenMP_CXX_FLAGS})
  if(NOT o MATCHES "^-W")  # warnings do not change the code
    string(APPEND DRUMROLL_FLAGS " ${o}")
  endif()
endforeach()
string(APPEND DRUMROLL_FLAGS " -fPIC")  # drumroll_core's POSITION_INDEPENDENT_CODE, below
string(REGEX REPLACE " *-march=[^ ]*" "" DRUMROLL_FLAGS "${DRUMROLL_FLAGS}")
string(STRIP "${DRUMROLL_FLAGS}" DRUMROLL_FLAGS)
if(NOT "${CMAKE_CXX_FLAGS_${DRUMROLL_BUILD_TYPE}}" MATCHES "-march=")
  set(DRUMROLL_TARGET "compiler default")
elseif(DRUMROLL_ARCH STREQUAL "native")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target OUTPUT_VARIABLE out ERROR_QUIET)
  string(REGEX MATCH "-march=[ \t]*([^ \t\n]+)" m "${out}")
  set(resolved "${CMAKE_MATCH_1}")
  # What native expands to on this host (instruction-set switches, cache sizes): a hash of it
  # tells two hosts with the same -march name but different features apart.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -E -v -x c++ /dev/null -o /dev/null
                  ERROR_VARIABLE err OUTPUT_QUIET)
  string(REGEX MATCH "cc1plus[^\n]*" expansion "${err}")
  string(REGEX MATCHALL "(-m[^ ]+|--param[= ][^ ]+)" expansion "${expansion}")
  string(SHA1 h "${expansion}")
  string(SUBSTRING "${h}" 0 8 h)
  set(DRUMROLL_TARGET "native (${resolved}, ${h})")
else()
  set(DRUMROLL_TARGET "${DRUMROLL_ARCH}")
endif()
set(DRUMROLL_BUILD_ID_CPP ${CMAKE_BINARY_DIR}/generated/build_id.cpp)
set(DRUMROLL_BUILD_ID_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${DRUMROLL_BUILD_ID_CPP}
  "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" "-DFLAGS=${DRUMROLL_FLAGS}"
  "-DTARGET=${DRUMROLL_TARGET}" -DBULLET=${BULLET_VERSION} -DEIGEN=${Eigen3_VERSION}
  -P ${CMAKE_SOURCE_DIR}/cmake/build_id.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${DRUMROLL_BUILD_ID_ARGS})  # exists before the first build
# Rerun on every build (a commit changes the revision without a reconfigure); the script
# rewrites the file only when the identity changed.
add_custom_target(drumroll_build_id ALL COMMAND ${CMAKE_COMMAND} ${DRUMROLL_BUILD_ID_ARGS}
  BYPRODUCTS ${DRUMROLL_BUILD_ID_CPP} VERBATIM)

file(GLOB_RECURSE DRUMROLL_SOURCES CONFIGURE_DEPENDS
  src/dem/*.cpp src/restart/*.cpp src/io/*.cpp src/scenario/*.cpp src/rigid/*.cpp src/coupling/*.cpp src/run/*.cpp src/sweep/*.cpp)
add_library(drumroll_core STATIC ${DRUMROLL_SOURCES} ${DRUMROLL_BUILD_ID_CPP})
add_dependencies(drumroll_core drumroll_build_id)
set_target_properties(drumroll_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(drumroll_core PUBLIC src ${HDF5_INCLUDE_DIRS})
target_compile_definitions(drumroll_core PUBLIC DRUMROLL_VERSION="${PROJECT_VERSION}")
target_link_libraries(drumroll_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES}
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json PkgConfig::BULLET ZLIB::ZLIB)
target_compile_definitions(drumroll_core PRIVATE DRUMROLL_PLOT_SWEEP="${CMAKE_SOURCE_DIR}/validation/plot_sweep.py"
  DRUMROLL_BANDS_DIR="${CMAKE_SOURCE_DIR}/validation/report/fidelity_bands")
if(MPI_CXX_FOUND)
  target_compile_definitions(drumroll_core PUBLIC DRUMROLL_HAVE_MPI)
  target_link_libraries(drumroll_core PUBLIC MPI::MPI_CXX)
endif()

# Large blocks on transparent huge pages (src/app/huge_pages.cpp): the executables only.
add_library(drumroll_huge_pages OBJECT src/app/huge_pages.cpp)
add_executable(drumroll src/app/main.cpp)
target_link_libraries(drumroll PRIVATE drumroll_core drumroll_huge_pages CLI11::CLI11)

# Tests: one Catch2 binary; ctest entries by tag so the default suite and the long suite are
# separate labels (`ctest -L default`, `ctest -L long`).
enable_testing()
file(GLOB_RECURSE DRUMROLL_TESTS CONFIGURE_DEPENDS tests/*.cpp)
add_executable(drumroll_tests ${DRUMROLL_TESTS})
target_link_libraries(drumroll_tests PRIVATE drumroll_core drumroll_huge_pages Catch2::Catch2)
target_include_directories(drumroll_tests PRIVATE tests)
target_compile_definitions(drumroll_tests PRIVATE
  DRUMROLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DRUMROLL_BINARY="$<TARGET_FILE:drumroll>")
add_dependencies(drumroll_tests drumroll)
include(${CMAKE_CURRENT_SOURCE_DIR}/tests/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/python_module.cmake)

file(GLOB DRUMROLL_BENCH CONFIGURE_DEPENDS bench/*.cpp validation/checks/*.cpp)
foreach(src ${DRUMROLL_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE drumroll_core drumroll_huge_pages CLI11::CLI11)
  target_compile_definitions(${name} PRIVATE DRUMROLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
