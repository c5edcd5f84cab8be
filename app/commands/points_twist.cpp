// factstudio points-twist: the displacement twist of a stage from three points measured
// before and after a move, as the paper's script computes it, beside the exact finite screw.

#include <memory>
#include <optional>
#include <sstream>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/scene/points_file.h"
#include "app/output/report.h"
#include "app/scene/units.h"
#include "fact/point_twist.h"

namespace app::commands {

namespace {

fact::Vec3 parsePoint(const std::string& text, const UnitSystem& u) {
  std::string t = text;
  for (char& ch : t)
    if (ch == ',') ch = ' ';
  std::istringstream in(t);
  fact::Vec3 p;
  std::string item;
  int k = 0;
  while (in >> item) {
    if (k == 3) throw UnitError("--reference: expected X,Y,Z, got \"" + text + "\"");
    p[k++] = parseQuantity(item, Dimension::Length, u);
  }
  if (k != 3) throw UnitError("--reference: expected X,Y,Z, got \"" + text + "\"");
  return p;
}

}  // namespace

Command pointsTwistCommand() {
  return {"points-twist",
          "displacement twist of a stage from three points before and after a move",
          {{"factstudio points-twist --before scenes/measured/table3-0psi.csv --after scenes/measured/table3-5psi.csv --plane y=0 --reference 0,0,4.88",
            "Table 3's measured motion at 5 psi"}},
          "",
          [](CLI::App& cli) {
            struct Options {
              std::string before, after, plane, reference, units = "in";
              bool json = false, quiet = false;
            };
            auto o = std::make_shared<Options>();
            cli.add_option("--before", o->before, "CSV file with three rows x,y,z")->required();
            cli.add_option("--after", o->after, "CSV file with the same three points after the move")->required();
            cli.add_option("--plane", o->plane, "report the axis point where it crosses this plane, e.g. y=0");
            cli.add_option("--reference", o->reference, "point X,Y,Z where rotations/translations are reported (default 0,0,0)");
            cli.add_option("--units", o->units, "length unit of the files (default in)");
            cli.add_flag("--json", o->json, "print JSON");
            cli.add_flag("-q,--quiet", o->quiet, "no progress messages on stderr");
            return [o]() {
              const UnitSystem units = UnitSystem::make(o->units, "N");
              const fact::StagePoints before = readStagePoints(o->before, units);
              const fact::StagePoints after = readStagePoints(o->after, units);
              for (const auto& [pts, path] : {std::pair{&before, &o->before}, std::pair{&after, &o->after}}) {
                try {
                  fact::frameFromPoints(*pts);
                } catch (const std::invalid_argument& e) {
                  throw std::invalid_argument(*path + ": " + e.what());  // which of the two files
                }
              }
              std::optional<fact::Plane> plane;
              if (!o->plane.empty()) plane = parsePlane(o->plane, units);
              const fact::Vec3 reference = o->reference.empty() ? fact::Vec3::Zero() : parsePoint(o->reference, units);
              const Json r = pointsTwistJson(before, after, units, reference, plane);
              printReport(r, o->json, o->json ? "" : pointsTwistText(r));
              return 0;
            };
          }};
}

}  // namespace app::commands
