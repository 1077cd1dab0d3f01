cmake_minimum_required(VERSION 3.20)
project(fog_toolkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(FOG_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FOG_COVERAGE "Build with gcov coverage instrumentation" OFF)
option(FOG_WERROR "Treat warnings as errors" ON)
option(FOG_BUILD_BENCH "Build Google Benchmark targets" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_library(fog_warnings INTERFACE)
target_compile_options(fog_warnings INTERFACE -Wall -Wextra $<$<BOOL:${FOG_WERROR}>:-Werror>)
if(FOG_SANITIZE)
  target_compile_options(fog_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fog_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(FOG_COVERAGE)
  target_compile_options(fog_warnings INTERFACE --coverage -O0 -g)
  target_link_options(fog_warnings INTERFACE --coverage)
endif()

find_package(Boost 1.74 REQUIRED)            # Interval, Multiprecision, Odeint are header-only
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(MPFR REQUIRED)
find_package(MPFI REQUIRED)
if(FOG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

enable_testing()

add_subdirectory(lib)
add_subdirectory(apps)
add_subdirectory(experiments)
add_subdirectory(proofs)
add_subdirectory(tests)
if(FOG_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- CMake package: cmake --install <build> --prefix P installs headers, libraries, executables
#      and P/lib/cmake/fog/fogConfig.cmake (targets fog::model, fog::explore, fog::rigorous)
set(FOG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fog)
install(EXPORT fogTargets NAMESPACE fog:: FILE fogTargets.cmake DESTINATION ${FOG_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/fogConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/fogConfig.cmake INSTALL_DESTINATION ${FOG_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fogConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fogConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fogConfigVersion.cmake
              ${CMAKE_CURRENT_SOURCE_DIR}/cmake/FindMPFR.cmake ${CMAKE_CURRENT_SOURCE_DIR}/cmake/FindMPFI.cmake
        DESTINATION ${FOG_CMAKE_DIR})
