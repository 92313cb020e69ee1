cmake_minimum_required(VERSION 3.25)
project(tcsim VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

option(TCSIM_FUZZ "Build the libFuzzer target for the case loader (needs clang)" OFF)

# All dependencies come from Debian packages (tools/setup.sh installs them).
find_package(SUNDIALS 6 REQUIRED COMPONENTS ida sunlinsolklu sunmatrixsparse nvecserial)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 QUIET)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

set(TCSIM_WARNINGS -Wall -Wextra -Wpedantic)

# One library per architectural layer would force a strict dependency order the models do not
# have (controllers plug into the engine, the engine runs the models); one core library keeps the
# layout in the folders and the linking simple.
file(GLOB_RECURSE TCSIM_CORE_SOURCES CONFIGURE_DEPENDS
     src/engine/*.cpp src/grid/*.cpp src/machines/*.cpp src/tcsc/*.cpp
     src/control/*.cpp src/io/*.cpp src/analysis/*.cpp src/app/*.cpp)
list(FILTER TCSIM_CORE_SOURCES EXCLUDE REGEX "src/app/main\\.cpp$")
add_library(tcsim_core STATIC ${TCSIM_CORE_SOURCES})
target_include_directories(tcsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(tcsim_core PRIVATE ${TCSIM_WARNINGS})
target_link_libraries(tcsim_core PUBLIC
  SUNDIALS::ida SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse SUNDIALS::nvecserial
  Eigen3::Eigen yaml-cpp fmt::fmt)
# Eigen's unsupported modules (AutoDiff, Polynomials) trip -Wextra; treat Eigen as a system header.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(tcsim_core SYSTEM PUBLIC ${_eigen_inc})

add_executable(tcsim src/app/main.cpp)
target_compile_options(tcsim PRIVATE ${TCSIM_WARNINGS})
target_link_libraries(tcsim PRIVATE tcsim_core)
set_target_properties(tcsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
