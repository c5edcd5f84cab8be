# Images and PNG files, cameras, the Embree 3 ray tracer, the OSMesa rasterizer, video.
find_package(embree 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(nlohmann_json REQUIRED)
fact_record_version(Embree "${embree_VERSION}")
fact_record_version(OSMesa "${OSMESA_VERSION}")
fact_record_version(libpng "${PNG_VERSION_STRING}")
fact_record_version(libjpeg "${JPEG_VERSION}")
fact_record_version(FreeType "${FREETYPE_VERSION_STRING}")

add_library(factstudio_render image.cpp png.cpp image_file.cpp vector_figure.cpp output_file.cpp gltf.cpp camera.cpp image_diff.cpp video.cpp turntable.cpp text.cpp annotation.cpp plot.cpp ray_tracer.cpp osmesa_rasterizer.cpp)
add_library(FactStudio::render ALIAS factstudio_render)
target_link_libraries(factstudio_render PUBLIC FactStudio::geometry PRIVATE Freetype::Freetype PNG::PNG JPEG::JPEG nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS} factstudio_warnings)

# The Embree tracer is a module opened at the first RayTracer (geometry/module.h), so that
# commands that never ray-trace never load Embree and TBB. It carries its own copies of the
# camera and image code it uses; only its entry point is exported.
add_library(factstudio_embree MODULE embree_ray_tracer.cpp camera.cpp image.cpp)
target_include_directories(factstudio_embree PRIVATE $<TARGET_PROPERTY:FactStudio::geometry,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(factstudio_embree PRIVATE embree Threads::Threads factstudio_warnings)
set_target_properties(factstudio_embree PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/factstudio
                                                   CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(factstudio_render factstudio_embree)
# OSMesa's headers only: the library is opened at the first raster render (osmesa_rasterizer.cpp).
target_include_directories(factstudio_render PRIVATE ${OSMESA_INCLUDE_DIRS})
# The tracer's packet loops vectorise only when sqrt need not set errno (it is never given a
# negative number there). No fused multiply-adds: the AVX-512, AVX2 and baseline builds of
# those loops (and clang's, in the sanitizer build) then give the same bits, so images do
# not depend on the processor.
set_source_files_properties(embree_ray_tracer.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
