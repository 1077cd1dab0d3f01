# checker/ -- fog-check, the independent certificate checker (issue 12).
# It shares NO code with the provers: no fog/ header, no fog_* target. Its arithmetic is
# FLINT/Arb ball arithmetic; the only shared pieces are the JSON parser (nlohmann_json) and the
# CLI parser (CLI11). tests: checker/tests/ (independence, tamperings, faulty provers).
find_path(FOGCHECK_ARB_INCLUDE arb.h PATH_SUFFIXES flint arb)
find_path(FOGCHECK_FLINT_INCLUDE flint/flint.h)
find_library(FOGCHECK_ARB_LIB NAMES flint-arb arb)
find_library(FOGCHECK_FLINT_LIB NAMES flint)
find_library(FOGCHECK_GMP_LIB NAMES gmp)
find_library(FOGCHECK_MPFR_LIB NAMES mpfr)  # FLINT/Arb's own dependency (linked for Arb, never called by fog-check)
if(NOT FOGCHECK_ARB_INCLUDE OR NOT FOGCHECK_ARB_LIB OR NOT FOGCHECK_FLINT_LIB OR NOT FOGCHECK_FLINT_INCLUDE)
  message(FATAL_ERROR "fog-check needs FLINT/Arb: apt-get install libflint-arb-dev libflint-dev")
endif()

add_executable(fog-check
  src/main.cpp src/ball.cpp src/parse.cpp src/model.cpp src/orbit.cpp src/checks.cpp src/cascade.cpp src/regions.cpp src/cantor.cpp
  src/nonlinear.cpp src/basin.cpp src/fate.cpp)
target_include_directories(fog-check PRIVATE ${FOGCHECK_ARB_INCLUDE} ${FOGCHECK_FLINT_INCLUDE} ${FOGCHECK_FLINT_INCLUDE}/flint)
target_link_libraries(fog-check PRIVATE ${FOGCHECK_ARB_LIB} ${FOGCHECK_FLINT_LIB} ${FOGCHECK_MPFR_LIB} ${FOGCHECK_GMP_LIB} nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
target_compile_options(fog-check PRIVATE -Wall -Wextra $<$<BOOL:${FOG_WERROR}>:-Werror>)

# for the independence test: the target's link libraries as configured
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/checker/fog-check-link-libraries.txt
     CONTENT "$<TARGET_PROPERTY:fog-check,LINK_LIBRARIES>\n")
add_subdirectory(tests)
