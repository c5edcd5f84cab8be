#include "app/output/report_csv.h"

#include <fmt/format.h>

#include <filesystem>
#include <vector>

#include "app/output/gallery.h"
#include "render/output_file.h"

namespace app {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

namespace {

std::string field(const std::string& text) { return csvField(text); }

// Shortest text that reads back as the same double; empty for a missing value.
std::string number(const Json& x) {
  if (x.is_number()) return fmt::format("{}", x.get<double>());
  if (x.is_string()) return field(x.get<std::string>());
  return "";
}

std::string row(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? "," : "") + cells[k];
  return line + "\n";
}

void append(std::vector<std::string>& cells, const Json& v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) cells.push_back(v.is_array() && k < v.size() ? number(v[k]) : "");
}

std::vector<std::string> xyz(const std::string& name, const std::string& unit) {
  return {name + "_x (" + unit + ")", name + "_y (" + unit + ")", name + "_z (" + unit + ")"};
}

std::vector<std::string> twistHeader(const std::string& prefix, const std::string& L) {
  std::vector<std::string> h;
  for (const char* w : {"w1", "w2", "w3"}) h.push_back(prefix + w + " (rad)");
  for (const char* v : {"v1", "v2", "v3"}) h.push_back(prefix + v + " (" + L + ")");
  return h;
}

void concat(std::vector<std::string>& a, const std::vector<std::string>& b) { a.insert(a.end(), b.begin(), b.end()); }

// The Eq. (17) columns of one motion (linear, or the large model's finite screw).
void motionCells(std::vector<std::string>& cells, const Json& m) {
  cells.push_back(m.contains("kind") ? field(m["kind"].get<std::string>()) : "");
  cells.push_back(m.contains("dtheta") ? number(m["dtheta"]) : "");
  append(cells, m.value("v", Json()), 3);
  append(cells, m.value("c", Json()), 3);
  cells.push_back(m.contains("p") ? number(m["p"]) : "");
  const Json at = m.value("at_reference", Json::object());
  append(cells, at.value("rotation", Json()), 3);
  append(cells, at.value("translation", Json()), 3);
}

}  // namespace

std::map<std::string, std::string> analysisCsv(const Json& r) {
  const std::string L = r["units"]["length"], F = r["units"]["force"], M = r["units"]["moment"];
  std::map<std::string, std::string> files;

  std::string c = row({"name", "kind", "from_x (" + L + ")", "from_y (" + L + ")", "from_z (" + L + ")", "to_x (" + L + ")", "to_y (" + L + ")",
                       "to_z (" + L + ")", "length (" + L + ")", "active", "loads"});
  for (const Json& k : r["constraints"]) {
    std::vector<std::string> cells{field(k["name"]), field(k["kind"])};
    append(cells, k["from"], 3);
    append(cells, k["to"], 3);
    cells.push_back(number(k["length"]));
    cells.push_back(k["active"].get<bool>() ? "true" : "false");
    cells.push_back(std::to_string(k["loads"].get<int>()));
    c += row(cells);
  }
  files["constraints.csv"] = c;

  // W = K_TW T: rows are wrench components [f; tau], columns twist components [w; v].
  std::string s = row([&] {
    std::vector<std::string> h{"row"};
    concat(h, twistHeader("", L));
    return h;
  }());
  const char* rows[] = {"f1", "f2", "f3", "tau1", "tau2", "tau3"};
  for (std::size_t i = 0; i < 6; ++i) {
    std::vector<std::string> cells{std::string(rows[i]) + " (" + (i < 3 ? F : M) + ")"};
    append(cells, r["stiffness"]["K_TW"][i], 6);
    s += row(cells);
  }
  files["stiffness.csv"] = s;

  std::vector<std::string> fh{"twist"};
  concat(fh, twistHeader("", L));
  std::string pfs = row(fh);
  std::size_t n = 0;
  for (const Json& t : r["freedom_space"]["basis"]) {
    std::vector<std::string> cells{std::to_string(++n)};
    append(cells, t, 6);
    pfs += row(cells);
  }
  files["freedom_space.csv"] = pfs;

  std::vector<std::string> ah{"constraint", "load", "kind", "per"};
  concat(ah, twistHeader("", L));
  std::string afs = row(ah);
  for (const Json& t : r["afs"]["twists"]) {
    std::vector<std::string> cells{field(t["constraint"]), std::to_string(t["load"].get<int>()), field(t["kind"]), field(t["per"])};
    append(cells, t["twist"], 6);
    afs += row(cells);
  }
  files["afs.csv"] = afs;

  std::vector<std::string> mh{"name", "source", "model", "load", "load_magnitude", "load_unit", "kind", "dtheta (rad)"};
  concat(mh, xyz("v", "1"));
  concat(mh, xyz("c", L));
  mh.push_back("p (" + L + "/rad)");
  concat(mh, xyz("rotation", "rad"));
  concat(mh, xyz("translation", L));
  std::string motions = row(mh);
  for (const Json& m : r["motions"]) {
    const Json load = m.value("load", Json::object());
    const auto lead = [&](const char* model, const Json& l) {
      return std::vector<std::string>{field(m["name"]), field(m["source"]), model, l.contains("kind") ? field(l["kind"].get<std::string>()) : "",
                                      l.contains("magnitude") ? number(l["magnitude"]) : "", l.contains("unit") ? field(l["unit"].get<std::string>()) : ""};
    };
    std::vector<std::string> cells = lead("linear", load);
    motionCells(cells, m);
    motions += row(cells);
    if (m.contains("large") && m["large"].contains("finite_screw")) {
      std::vector<std::string> large = lead("large", m["large"].value("load", load));
      motionCells(large, m["large"]["finite_screw"]);
      motions += row(large);
    }
  }
  files["motions.csv"] = motions;
  return files;
}

void writeAnalysisCsv(const Json& report, const std::string& dir) {
  render::makeOutputFolder(dir);
  for (const auto& [name, text] : analysisCsv(report)) writeFileAtomically((std::filesystem::path(dir) / name).string(), text);
}

}  // namespace app
