# The command-line front end: one program, `fog`, whose subcommands are the files cmd_*.cpp
# (each registers itself with fog::cli::Registrar).
file(GLOB FOG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fog/*.cpp)
add_executable(fog ${FOG_CLI_SOURCES})
target_include_directories(fog PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fog)
target_link_libraries(fog PRIVATE fog_explore fog_rigorous CLI11::CLI11)
install(TARGETS fog RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
