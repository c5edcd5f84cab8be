# The paper's math: screw theory, stiffness, freedom/constraint spaces, FACT types, actuation.
# Eigen only; no I/O. Built once as position-independent objects, then as libfact.a
# (FactStudio::fact_static, which the rest of FACT Studio links) and libfact.so
# (FactStudio::fact), both installed with a CMake package and a pkg-config file.
add_library(factstudio_fact_objects OBJECT
  rigid_transform.cpp
  screw.cpp
  stiffness.cpp
  mechanism.cpp
  spaces.cpp
  fact_type.cpp
  fact_library.cpp
  actuation.cpp
  point_twist.cpp
  tca.cpp
  analysis.cpp
  synthesis.cpp
  rod.cpp
  arrowhead.cpp
  large_deflection.cpp
  least_squares.cpp
  workspace.cpp)
set_target_properties(factstudio_fact_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(factstudio_fact_objects PUBLIC Eigen3::Eigen PRIVATE factstudio_warnings)
target_include_directories(factstudio_fact_objects PUBLIC ${PROJECT_SOURCE_DIR})

foreach(kind static shared)
  string(TOUPPER ${kind} KIND)
  add_library(factstudio_fact_${kind} ${KIND} $<TARGET_OBJECTS:factstudio_fact_objects>)
  target_include_directories(factstudio_fact_${kind} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/factstudio>)
  target_link_libraries(factstudio_fact_${kind} PUBLIC Eigen3::Eigen)
  target_compile_definitions(factstudio_fact_${kind} PUBLIC $<$<CONFIG:Debug>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)
  set_target_properties(factstudio_fact_${kind} PROPERTIES OUTPUT_NAME fact)
endforeach()
target_compile_definitions(factstudio_fact_objects PUBLIC $<$<CONFIG:Debug>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)
set_target_properties(factstudio_fact_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                                                        EXPORT_NAME fact)
set_target_properties(factstudio_fact_static PROPERTIES EXPORT_NAME fact_static)
add_library(FactStudio::fact ALIAS factstudio_fact_shared)
add_library(FactStudio::fact_static ALIAS factstudio_fact_static)
