#pragma once
// The model description: a Scene's robot as JSON, in SI, with everything the models need
// (constraints and their sections and loads, TCA chambers, calibrations, actuation entries,
// measured motions, the model's options) and nothing they do not (views, meshes, file
// locations). `factstudio export SCENE -o robot.json` writes it; a program on the model
// library alone (the browser's solver, a notebook) reads it back without a YAML parser.
// docs/api.md describes the layout.

#include <string>

#include "app/scene/scene.h"

namespace app {

/// The description's format name and version, written into each as "format" and "version".
inline constexpr const char* kModelFormat = "factstudio-model";
inline constexpr int kModelFormatVersion = 1;

/// `scene` as a model description (JSON text, two-space indent). Every number is SI.
std::string modelJson(const Scene& scene);

/// A Scene from a model description: the robot and its actuation as modelJson wrote them,
/// without views or meshes. Throws SceneError naming `label` and the field (a JSON path,
/// "constraints[2].section.EA") for a description that is not one, and fact::MechanismError
/// for a mechanism the analysis cannot accept.
Scene sceneFromModelJson(const std::string& text, const std::string& label);

}  // namespace app
