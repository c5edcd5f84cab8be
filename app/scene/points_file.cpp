#include "app/scene/points_file.h"

#include <fstream>
#include <sstream>

#include "app/scene/scene.h"
#include "app/scene/yaml_reader.h"

namespace app {

fact::StagePoints readStagePoints(const std::string& path, const UnitSystem& units) {
  return parseStagePoints(detail::readTextFile(path, "points file"), path, units);
}

fact::StagePoints parseStagePoints(const std::string& content, const std::string& path, const UnitSystem& units) {
  std::istringstream in(content);
  fact::StagePoints pts;
  std::size_t count = 0;
  std::string text;
  int lineNo = 0;
  bool headerAllowed = true;
  while (std::getline(in, text)) {
    ++lineNo;
    if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    for (char& ch : text)
      if (ch == ',' || ch == ';' || ch == '\t' || ch == '\r') ch = ' ';
    std::istringstream row(text);
    std::string field;
    std::vector<std::string> fields;
    while (row >> field) fields.push_back(field);
    if (fields.empty()) continue;
    const bool numeric = std::isdigit(static_cast<unsigned char>(fields[0][0])) || fields[0][0] == '-' || fields[0][0] == '+' || fields[0][0] == '.';
    if (!numeric && headerAllowed) {  // a header such as "x,y,z"
      headerAllowed = false;
      continue;
    }
    headerAllowed = false;
    if (fields.size() != 3)
      throw SceneError({path, lineNo, 1}, "", "expected three coordinates x,y,z, found " + std::to_string(fields.size()) + " fields");
    if (count == 3) throw SceneError({path, lineNo, 1}, "", "more than three points: give exactly three stage points");
    for (int k = 0; k < 3; ++k) {
      try {
        pts[count][k] = parseQuantity(fields[static_cast<std::size_t>(k)], Dimension::Length, units);
      } catch (const UnitError& e) {
        throw SceneError({path, lineNo, 1}, std::string(1, "xyz"[k]), e.what());
      }
    }
    ++count;
  }
  if (count != 3) throw SceneError({path, lineNo, 0}, "", "found " + std::to_string(count) + " points; give exactly three stage points");
  return pts;
}

}  // namespace app
