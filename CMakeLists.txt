cmake_minimum_required(VERSION 3.20)
project(drumroll VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -march=native -g -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas -Wno-maybe-uninitialized)  # GCC 12 false positives inside Eigen
# Nothing reads errno after a math call; without this GCC keeps every square root a scalar call
# (to set errno on a negative argument) and will not vectorise a loop that has one.
add_compile_options(-fno-math-errno)

# Every dependency is a Debian package (scripts/install_deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet: the plain `bullet` package / find_package(Bullet) is single precision,
# too coarse to resolve micrometre overlaps against a container 0.1 m from the origin.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# MPI (OpenMPI from Debian) spreads sweep cases over ranks; without it a sweep runs on one machine.
find_package(MPI COMPONENTS CXX)

file(GLOB_RECURSE DRUMROLL_SOURCES CONFIGURE_DEPENDS
  src/dem/*.cpp src/restart/*.cpp src/io/*.cpp src/scenario/*.cpp src/rigid/*.cpp src/coupling/*.cpp src/run/*.cpp src/sweep/*.cpp)
add_library(drumroll_core STATIC ${DRUMROLL_SOURCES})
target_include_directories(drumroll_core PUBLIC src ${HDF5_INCLUDE_DIRS})
target_compile_definitions(drumroll_core PUBLIC DRUMROLL_VERSION="${PROJECT_VERSION}")
target_link_libraries(drumroll_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES}
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json PkgConfig::BULLET)
target_compile_definitions(drumroll_core PRIVATE DRUMROLL_PLOT_SWEEP="${CMAKE_SOURCE_DIR}/validation/plot_sweep.py")
if(MPI_CXX_FOUND)
  target_compile_definitions(drumroll_core PUBLIC DRUMROLL_HAVE_MPI)
  target_link_libraries(drumroll_core PUBLIC MPI::MPI_CXX)
endif()

add_executable(drumroll src/app/main.cpp)
target_link_libraries(drumroll PRIVATE drumroll_core CLI11::CLI11)

# Tests: one Catch2 binary; ctest entries by tag so the default suite and the long suite are
# separate labels (`ctest -L default`, `ctest -L long`).
enable_testing()
file(GLOB_RECURSE DRUMROLL_TESTS CONFIGURE_DEPENDS tests/*.cpp)
add_executable(drumroll_tests ${DRUMROLL_TESTS})
target_link_libraries(drumroll_tests PRIVATE drumroll_core Catch2::Catch2)
target_include_directories(drumroll_tests PRIVATE tests)
target_compile_definitions(drumroll_tests PRIVATE
  DRUMROLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DRUMROLL_BINARY="$<TARGET_FILE:drumroll>")
add_dependencies(drumroll_tests drumroll)
include(${CMAKE_CURRENT_SOURCE_DIR}/tests/tests.cmake)

file(GLOB DRUMROLL_BENCH CONFIGURE_DEPENDS bench/*.cpp validation/checks/*.cpp)
foreach(src ${DRUMROLL_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE drumroll_core CLI11::CLI11)
  target_compile_definitions(${name} PRIVATE DRUMROLL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
