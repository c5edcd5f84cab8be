# The paper's math: screw theory, stiffness, freedom/constraint spaces, FACT types, actuation.
# Eigen only; no I/O.
add_library(fact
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
  large_deflection.cpp)
add_library(fact::fact ALIAS fact)
target_include_directories(fact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fact PUBLIC Eigen3::Eigen PRIVATE fact_warnings)
target_compile_definitions(fact PUBLIC $<$<CONFIG:Debug>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)
