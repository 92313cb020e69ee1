cmake_minimum_required(VERSION 3.25)
project(tcsim VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")


# All dependencies come from Debian packages (tools/setup.sh installs them).
find_package(SUNDIALS 6 REQUIRED COMPONENTS ida sunlinsolklu sunmatrixsparse nvecserial)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# MPI for `tcsim batch` over ranks: optional, on when found (Debian's libopenmpi-dev).
find_package(MPI COMPONENTS CXX QUIET)
option(TCSIM_WITH_MPI "tcsim batch distributes runs over MPI ranks" ${MPI_CXX_FOUND})
if(TCSIM_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "TCSIM_WITH_MPI is ON but no MPI was found (apt-get install libopenmpi-dev)")
endif()

# libnlopt-cxx-dev (tcsim tune): its config sits in cmake/nlopt_cxx/, beside the C library's cmake/nlopt/.
find_package(NLopt CONFIG REQUIRED NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)

# Designated initialisers ({.min = 0, .doc = ...}) leave the other fields at their defaults on
# purpose; GCC 12 warns about that under -Wextra.
set(TCSIM_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# One static library per layer, so the dependency direction is explicit and a layer's tests
# build without the layers above it.
function(tcsim_layer name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  list(FILTER _srcs EXCLUDE REGEX "src/app/main\\.cpp$")
  if(NOT _srcs)
    set(_srcs ${CMAKE_CURRENT_SOURCE_DIR}/cmake/empty.cpp)
  endif()
  add_library(tcsim_${name} STATIC ${_srcs})
  target_include_directories(tcsim_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(tcsim_${name} PRIVATE ${TCSIM_WARNINGS})
  target_link_libraries(tcsim_${name} PUBLIC ${ARGN})
endfunction()

# Eigen's unsupported modules (AutoDiff, Polynomials) trip -Wextra; include Eigen as a system header.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_library(tcsim_deps INTERFACE)
target_include_directories(tcsim_deps SYSTEM INTERFACE ${_eigen_inc})
target_link_libraries(tcsim_deps INTERFACE
  SUNDIALS::ida SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::nvecserial
  yaml-cpp fmt::fmt)

tcsim_layer(io tcsim_deps)
tcsim_layer(engine tcsim_deps)
tcsim_layer(grid tcsim_engine tcsim_io)
tcsim_layer(machines tcsim_engine tcsim_io)
tcsim_layer(control tcsim_engine tcsim_io)
tcsim_layer(tcsc tcsim_engine tcsim_io tcsim_control)
tcsim_layer(analysis tcsim_engine tcsim_io)
tcsim_layer(app tcsim_grid tcsim_machines tcsim_control tcsim_tcsc tcsim_analysis NLopt::nlopt_cxx)
# IDA's vector arithmetic runs on these kernels (Debian's SUNDIALS is -O0): -O3 vectorises the
# element-wise loops, which leaves every result bitwise the same (no reassociation, no FMA on
# x86-64's baseline); the reductions stay in order.
set_property(SOURCE src/engine/serial_vector_ops.cpp APPEND PROPERTY COMPILE_OPTIONS -O3)
# `tcsim plot` runs tools/plot_run.py from the source tree it was built from.
set_property(SOURCE src/app/plot_run.cpp APPEND PROPERTY COMPILE_DEFINITIONS TCSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The MPI calls are a module (tcsim_mpi.so beside tcsim) that `tcsim batch` loads only under
# mpirun (app/batch_mpi.hpp): linking Open MPI into tcsim cost every process 8.5 ms at start.
if(TCSIM_WITH_MPI)
  add_library(tcsim_mpi MODULE src/mpi/batch_mpi_module.cpp)
  target_include_directories(tcsim_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(tcsim_mpi PRIVATE ${TCSIM_WARNINGS})
  target_link_libraries(tcsim_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(tcsim_mpi PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_compile_definitions(tcsim_app PRIVATE TCSIM_WITH_MPI)
  target_link_libraries(tcsim_app PUBLIC ${CMAKE_DL_LIBS})
endif()
add_library(tcsim_core INTERFACE)
target_link_libraries(tcsim_core INTERFACE tcsim_app)

add_executable(tcsim src/app/main.cpp)
target_compile_options(tcsim PRIVATE ${TCSIM_WARNINGS})
target_link_libraries(tcsim PRIVATE tcsim_core CLI11::CLI11)
set_target_properties(tcsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(TCSIM_WITH_MPI)
  add_dependencies(tcsim tcsim_mpi)
endif()

enable_testing()
add_subdirectory(tests)
include(cmake/fuzz.cmake)
add_subdirectory(bench)
