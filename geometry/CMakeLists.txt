# Spaces and mechanisms as geometry: figure extents, primitive meshes, drawings of the
# FACT spaces, and mesh import through assimp.
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
find_package(fmt REQUIRED)
fact_record_version(assimp "${assimp_VERSION}")
fact_record_version(CGAL "${CGAL_VERSION}")

add_library(factstudio_geometry extent.cpp mesh.cpp part_frames.cpp figure.cpp module.cpp file_access.cpp mesh_import.cpp mesh_file_checks.cpp isolated_import.cpp tca_mesh_cgal.cpp workspace_shape_cgal.cpp)
add_library(FactStudio::geometry ALIAS factstudio_geometry)
target_link_libraries(factstudio_geometry PUBLIC FactStudio::fact_static PRIVATE CGAL::CGAL fmt::fmt ${CMAKE_DL_LIBS} factstudio_warnings)
target_compile_definitions(factstudio_geometry PRIVATE FACT_BUILD_DIR="${PROJECT_BINARY_DIR}")

# assimp is a module opened at the first mesh import (module.h): scenes without meshes never
# load it, nor the libraries it brings (draco, minizip, brotli).
add_library(factstudio_assimp MODULE assimp_reader.cpp)
target_include_directories(factstudio_assimp PRIVATE $<TARGET_PROPERTY:FactStudio::fact_static,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(factstudio_assimp PRIVATE assimp::assimp factstudio_warnings)
set_target_properties(factstudio_assimp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/factstudio
                                                   CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(factstudio_geometry factstudio_assimp)
# CGAL stays in tca_mesh_cgal.cpp; its headers warn under -Wconversion.
set_source_files_properties(tca_mesh_cgal.cpp workspace_shape_cgal.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow")
