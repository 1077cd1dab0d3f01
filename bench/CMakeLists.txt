# Google Benchmark targets: every bench/bench_*.cpp becomes build/bin/bench_<name>.
file(GLOB FOG_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${FOG_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fog_explore fog_rigorous benchmark::benchmark)
endforeach()
