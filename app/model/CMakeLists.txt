# The studio's model library (FactStudio::model): a robot as a Scene, built in code, and
# what it does: both models' motions, calibrations, operating points, chamber and twist
# solves (app/model/), with the scene types and units it is described in (app/scene/'s
# scene.h and units.h), and its description as JSON (model_json.h). It builds on Eigen and
# the header-only fmt and nlohmann-json alone (no yaml-cpp, Embree, assimp, CGAL or OSMesa),
# so that a lab's program, the Python module and the WebAssembly build can link it without
# the rest (docs/api.md); tests/install/consumer/fig10_pose.cpp shows it.
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(factstudio_model STATIC motions.cpp model_json.cpp unit_json.cpp synthesized_scene.cpp workspace.cpp ../scene/units.cpp ../scene/scene_types.cpp)
add_library(FactStudio::model ALIAS factstudio_model)
set_target_properties(factstudio_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(factstudio_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(factstudio_model PUBLIC FactStudio::fact_static PRIVATE fmt::fmt-header-only nlohmann_json::nlohmann_json factstudio_warnings)
