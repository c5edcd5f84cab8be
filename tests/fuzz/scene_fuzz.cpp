// Fuzz harness: a scene file's text through everything `factstudio analyze --json` does
// with it (parse, validate, analyse, every motion by the linear model, the report, its
// text and its JSON, which refuses non-finite numbers).
#include <cstddef>
#include <cstdint>

#include "app/output/report.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;  // scenes are small; larger inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzzing::run<app::SceneError, app::UnitError, fact::MechanismError>([&] {
    const app::Scene scene = app::parseScene(text, "fuzz.yaml");
    const fact::Analysis a = fact::analyze(scene.mechanism);
    app::ModelOptions linear = scene.model;
    linear.model = app::MotionModel::Linear;  // the large model is the mutation test's (it is slow per input)
    const app::Json report = app::analysisJson(scene, a, app::computeMotions(scene, a, linear));
    app::analysisText(report);
    app::jsonText(report);
  });
  return 0;
}
