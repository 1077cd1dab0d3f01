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
