// factstudio diff: two PNG images compared, for regression tests of figures.

#include <cmath>
#include <memory>
#include <sstream>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/scene/units.h"
#include "render/image_diff.h"
#include "render/png.h"

namespace app::commands {

Command diffCommand() {
  return {"diff",
          "compare two PNG images (exit 0 within tolerance, 1 outside, 2 on error)",
          {{"factstudio diff robot.png robot.png --heatmap robot-diff.png", "render's second example against itself: within tolerance, and a heat map of the differences"}},
          "the images differ by more than the tolerance",
          [](CLI::App& cli) {
            struct Options {
              std::string a, b, heatmap;
              double maxRmse = 0.5, maxFraction = 0.001;
              int threshold = 2;
              bool json = false;
            };
            auto o = std::make_shared<Options>();
            cli.add_option("a", o->a, "first PNG")->required();
            cli.add_option("b", o->b, "second PNG")->required();
            cli.add_option("--max-rmse", o->maxRmse, "largest RMSE (0-255 scale) within tolerance (default 0.5)");
            cli.add_option("--max-pixel-fraction", o->maxFraction, "largest fraction of differing pixels within tolerance (default 0.001)");
            cli.add_option("--threshold", o->threshold, "a pixel differs when a channel differs by more than this (default 2)");
            cli.add_option("--heatmap", o->heatmap, "write a heat map of the differences to this PNG");
            cli.add_flag("--json", o->json, "print JSON");
            return [o]() {
              if (!(std::isfinite(o->maxRmse) && o->maxRmse >= 0)) throw UnitError("--max-rmse: must be a number from 0 up (0-255 scale)");
              if (!(o->maxFraction >= 0 && o->maxFraction <= 1)) throw UnitError("--max-pixel-fraction: must be between 0 and 1");
              if (o->threshold < 0 || o->threshold > 255) throw UnitError("--threshold: must be between 0 and 255 (a channel's difference)");
              const render::Png a = render::readPng(o->a), b = render::readPng(o->b);
              const render::DiffStats d = render::compare(a, b, o->threshold);
              if (!o->heatmap.empty()) render::writePng(render::heatMap(a, b), o->heatmap);
              const bool within = d.rmse <= o->maxRmse && d.fractionDiffering <= o->maxFraction;
              const Json j{{"rmse", d.rmse}, {"psnr", std::isinf(d.psnr) ? Json("infinite") : Json(d.psnr)},
                           {"max_abs", d.maxAbs}, {"mean_abs", d.meanAbs}, {"fraction_differing", d.fractionDiffering}, {"ssim", d.ssim},
                           {"within_tolerance", within}, {"max_rmse", o->maxRmse}, {"max_pixel_fraction", o->maxFraction}};
              std::ostringstream text;
              text << "RMSE " << d.rmse << " (max " << o->maxRmse << "), PSNR " << (std::isinf(d.psnr) ? std::string("inf") : std::to_string(d.psnr))
                   << " dB, SSIM " << d.ssim << ", max abs " << d.maxAbs << ", mean abs " << d.meanAbs << ", differing pixels " << d.fractionDiffering * 100.0 << "% (max "
                   << o->maxFraction * 100.0 << "%): " << (within ? "within tolerance" : "OUTSIDE tolerance") << "\n";
              printReport(j, o->json, text.str());
              return within ? 0 : kExitNotReachable;
            };
          }};
}

}  // namespace app::commands
