// Fuzz harness: a stage-points CSV file through `factstudio points-twist`'s reading and
// the twist it computes from two such files.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "app/scene/points_file.h"
#include "app/output/report.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The first half and the second as the before and after files.
  const std::string before = text.substr(0, size / 2), after = text.substr(size / 2);
  fuzzing::run<app::SceneError, app::UnitError, std::invalid_argument>([&] {
    const app::UnitSystem in = app::UnitSystem::make("in", "N");
    const fact::StagePoints b = app::parseStagePoints(before, "before.csv", in), a = app::parseStagePoints(after, "after.csv", in);
    app::jsonText(app::pointsTwistJson(b, a, in, fact::Vec3(0, 0, 0.1), std::nullopt));
  });
  return 0;
}
