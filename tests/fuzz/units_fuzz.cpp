// Fuzz harness: the quantity, sweep and plane parsers, and a pressure calibration built from
// the numbers they give, as scene files and the command line use them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "app/output/animate.h"
#include "app/scene/scene.h"
#include "fact/tca.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const app::UnitSystem u = app::UnitSystem::make("in", "lbf");
  for (int d = 0; d <= static_cast<int>(app::Dimension::Mass); ++d)
    fuzzing::run<app::UnitError>([&] { app::parseQuantity(text, static_cast<app::Dimension>(d), u); });
  fuzzing::run<app::UnitError>([&] { app::parseSweep(text, u); });
  fuzzing::run<app::UnitError>([&] { app::parsePlane(text, u); });
  // A calibration table from the text's whitespace-separated quantities, pressure and force in turn.
  fuzzing::run<app::UnitError, fact::CalibrationError>([&] {
    std::vector<double> p, f;
    std::size_t at = 0;
    for (int k = 0; at < text.size() && k < 16; ++k) {
      const std::size_t end = std::min(text.find(' ', at), text.size());
      const double v = app::parseQuantity(text.substr(at, end - at), k % 2 ? app::Dimension::Force : app::Dimension::Pressure, u);
      (k % 2 ? f : p).push_back(v);
      at = end + 1;
    }
    if (f.size() < p.size()) p.resize(f.size());
    const fact::PressureCalibration c(p, f, fact::PressureCalibration::Outside::Clamp);
    for (double x : p) c.pressure(c.force(x));
  });
  return 0;
}
