# One executable per theorem: proofs/prove-<name>.cpp becomes build/bin/prove-<name>.
# Proof executables link fog_rigorous and fog_model only, never the exploration code.
# Candidates reach them as data (a guess file, a box), not as trusted numbers.
file(GLOB FOG_PROOFS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prove-*.cpp)
foreach(src ${FOG_PROOFS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fog_rigorous CLI11::CLI11)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
file(GLOB FOG_CHECKERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/check-*.cpp)
foreach(src ${FOG_CHECKERS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fog_rigorous CLI11::CLI11)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
# the ONE cascade-certificate checker (common/check_cascade.hpp), behind check-certificate and
# prove-cascade --check
target_sources(check-certificate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common/check_cascade.cpp)
target_sources(prove-cascade PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common/check_cascade.cpp)

# The proof runs themselves, as CTest tests (label "proof"): each must exit 0 (proven) and write a
# certificate that the same-code checker accepts. Small sizes (CI); paper/make_all.sh runs the full ones.
set(FOG_PROOF_OUT ${CMAKE_BINARY_DIR}/proof_runs)
file(MAKE_DIRECTORY ${FOG_PROOF_OUT})
add_test(NAME proof_default COMMAND prove-default --out ${FOG_PROOF_OUT}/default)
add_test(NAME proof_periodic_orbit_p3 COMMAND prove-periodic-orbit --period 3 --certificate ${FOG_PROOF_OUT}/p3.json)
add_test(NAME proof_step COMMAND prove-step --w -0.42 --certificate ${FOG_PROOF_OUT}/step.json)
add_test(NAME proof_horseshoe COMMAND prove-horseshoe --certificate ${FOG_PROOF_OUT}/horseshoe.json)
add_test(NAME proof_cascade_k4 COMMAND prove-cascade --quiet --levels 4 --no-chaos
         --guess ${CMAKE_SOURCE_DIR}/proofs/data/cascade_guess.json --out ${FOG_PROOF_OUT}/cascade_k4.json)
add_test(NAME proof_check_p3 COMMAND check-certificate ${FOG_PROOF_OUT}/p3.json)
add_test(NAME proof_check_cascade_k4 COMMAND check-certificate ${FOG_PROOF_OUT}/cascade_k4.json)
set_tests_properties(proof_check_p3 PROPERTIES DEPENDS proof_periodic_orbit_p3)
set_tests_properties(proof_check_cascade_k4 PROPERTIES DEPENDS proof_cascade_k4)
set_tests_properties(proof_default proof_periodic_orbit_p3 proof_step proof_horseshoe proof_cascade_k4
                     proof_check_p3 proof_check_cascade_k4 PROPERTIES LABELS proof TIMEOUT 900)
