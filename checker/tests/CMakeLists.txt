# Tests of fog-check (issue 12).
#   fogcheck_independence (unit): no fog/ include under checker/, no fog_* link, no fog:: symbol.
#   fogcheck_tamper (proof): certificates made by the prove-* executables at test time are
#     confirmed; 50+ tampered copies are rejected; malformed input exits 2.
#   fogcheck_nonlinear (proof): nonlinear (Eq. 10) certificates confirmed, tampered copies rejected.
#   fogcheck_faults (fault): provers built with a deliberate fault (FOG_FAULT=ALL, selected at run
#     time by the env var FOG_FAULT) certify false facts; fog-check rejects them (tests/faults.sh).
add_test(NAME fogcheck_independence
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/independence.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(fogcheck_independence PROPERTIES LABELS "unit;proof")
add_test(NAME fogcheck_self_test COMMAND ${CMAKE_BINARY_DIR}/bin/fog-check --self-test)
set_tests_properties(fogcheck_self_test PROPERTIES LABELS unit)
# the two unit tests above run fog-check, so the sanitizer pass (which builds only fog_unit_tests)
# must build it too
if(TARGET fog_unit_tests)
  add_dependencies(fog_unit_tests fog-check)
endif()
add_test(NAME fogcheck_tamper COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tamper.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(fogcheck_tamper PROPERTIES LABELS proof TIMEOUT 300)
add_test(NAME fogcheck_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fault-build ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(fogcheck_faults PROPERTIES LABELS "proof;fault" TIMEOUT 1500)
# fogcheck_cantor (proof, ~30 s): prove-cantor at the committed candidate tau_l = 5.45 (4096 pieces),
#   fog-check confirms its certificate and rejects tampered copies; bad input exits 2.
add_test(NAME fogcheck_cantor COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cantor.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(fogcheck_cantor PROPERTIES LABELS proof TIMEOUT 300)
# fogcheck_nonlinear_self_test (unit, < 1 s): fog-check's validated Taylor integrator (nonlinear.cpp)
#   on the small-angle field against its closed-form step (enclosures intersect and are tight), and
#   on the sine field (Eq. 10) at w = -0.42 against a 40-digit mpmath integration (nonlinear_ref.py).
add_test(NAME fogcheck_nonlinear_self_test COMMAND ${CMAKE_BINARY_DIR}/bin/fog-check --self-test-nonlinear)
set_tests_properties(fogcheck_nonlinear_self_test PROPERTIES LABELS unit)
# fogcheck_nonlinear (proof, ~6 s CPU): nonlinear period-3 and horseshoe certificates made by the
#   provers (--model ip-nonlinear) are CONFIRMED; 14 tampered copies (orbit end moved inward past the
#   orbit point, multiplier narrowed, model switched to "ip" or dropped, entropy changed, ...) rejected.
add_test(NAME fogcheck_nonlinear COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nonlinear.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(fogcheck_nonlinear PROPERTIES LABELS proof TIMEOUT 300)
# fogcheck_nonlinear2 (proof, ~10 s): nonlinear step (point, w box, freeze), freezing_boundary (both
#   models) and cascade (prove-cascade --model ip-nonlinear --levels 2) certificates made at test time
#   are CONFIRMED; fog-check narrows the nonlinear freezing boundary to two adjacent doubles and
#   confirms that one-ulp bracket; 29 tampered copies (the bracket moved one ulp either way, ends or
#   outcomes swapped, model switched, phi_1 past the checker's enclosure, slope narrowed, ...) rejected.
add_test(NAME fogcheck_nonlinear2 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nonlinear2.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(fogcheck_nonlinear2 PROPERTIES LABELS proof TIMEOUT 300)
# fogcheck_basin (proof, ~15 s): basin_boundary certificates made by prove-interventions at test time
#   (the basin theorem at the defaults, step-length = -0.0545 and push-off tau_r in [46.1, 46.105],
#   both with their witness) are CONFIRMED; tampered copies (w*'s enclosure one ulp past it,
#   multipliers narrowed, U widened, J moved, fate windows with gaps, a false no_slow_walking, tau_r,
#   param_box widened, witness) are rejected.
add_test(NAME fogcheck_basin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/basin.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(fogcheck_basin PROPERTIES LABELS proof TIMEOUT 300)
