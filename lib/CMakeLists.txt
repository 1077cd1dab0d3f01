# Three libraries, so that the rigour of every target is visible from what it links:
#   fog_model    -- parameters, exact constants (Value), I/O helpers; the model itself is the
#                   scalar-generic headers in include/fog/ (ip_model.hpp, biped.hpp).
#   fog_explore  -- double-precision exploration algorithms (step map, simulation, sweeps). NOT rigorous.
#   fog_rigorous -- interval / multiprecision arithmetic and the verified algorithms (interval
#                   Newton, Krawczyk, covering relations). Proof executables link only this and fog_model.
file(GLOB FOG_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/model/*.cpp)
file(GLOB FOG_EXPLORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/explore/*.cpp)
file(GLOB FOG_RIGOROUS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/rigorous/*.cpp)

add_library(fog_model STATIC ${FOG_MODEL_SOURCES})
target_include_directories(fog_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# the warning flags are for this build only, not for a project that installs and links the package
target_link_libraries(fog_model PUBLIC $<BUILD_INTERFACE:fog_warnings> Boost::boost Eigen3::Eigen MPFR::MPFR
                      nlohmann_json::nlohmann_json Threads::Threads)

add_library(fog_explore STATIC ${FOG_EXPLORE_SOURCES})
target_link_libraries(fog_explore PUBLIC fog_model NLopt::nlopt)

if(FOG_RIGOROUS_SOURCES)
  add_library(fog_rigorous STATIC ${FOG_RIGOROUS_SOURCES})
else()
  add_library(fog_rigorous INTERFACE)
endif()
if(FOG_RIGOROUS_SOURCES)
  target_link_libraries(fog_rigorous PUBLIC fog_model MPFI::MPFI MPFR::MPFR)
else()
  target_link_libraries(fog_rigorous INTERFACE fog_model MPFI::MPFI MPFR::MPFR)
endif()

# ---- installation: headers, the three libraries and fogConfig.cmake with the targets
#      fog::model, fog::explore, fog::rigorous (find_package(fog) in another project)
set_target_properties(fog_model PROPERTIES EXPORT_NAME model)
set_target_properties(fog_explore PROPERTIES EXPORT_NAME explore)
set_target_properties(fog_rigorous PROPERTIES EXPORT_NAME rigorous)
install(TARGETS fog_model fog_explore fog_rigorous EXPORT fogTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
