# Spaces and mechanisms as geometry: figure extents, primitive meshes, drawings of the
# FACT spaces, and mesh import through assimp.
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)

add_library(geometry extent.cpp mesh.cpp figure.cpp mesh_import.cpp mesh_file_checks.cpp isolated_import.cpp tca_mesh_cgal.cpp)
add_library(fact::geometry ALIAS geometry)
target_link_libraries(geometry PUBLIC fact::fact PRIVATE assimp::assimp CGAL::CGAL fact_warnings)
# CGAL stays in tca_mesh_cgal.cpp; its headers warn under -Wconversion.
set_source_files_properties(tca_mesh_cgal.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow")
