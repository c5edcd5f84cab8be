// The live robot (live_robot.h) as a WebAssembly module's C interface, for the viewer's
// Actuation panel: a page may hold several robots (one per 3D view), each loaded from its
// model description and addressed by the number factLiveLoad returns. Every call answers
// JSON text, {"error": "..."} when the input is not what it should be; the text stays valid
// until the next call.

#include <emscripten/emscripten.h>

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "app/model/model_json.h"
#include "app/web/live_robot.h"

namespace {

std::vector<std::unique_ptr<app::LiveRobot>> robots;
std::string answer;

const char* reply(const nlohmann::json& j) {
  answer = j.dump();
  return answer.c_str();
}

const char* failure(const std::exception& e) { return reply(nlohmann::json{{"error", e.what()}}); }

}  // namespace

extern "C" {

/// A robot from a model description (`factstudio export`'s JSON): its number and its
/// actuators, as LiveRobot::describe() gives them.
EMSCRIPTEN_KEEPALIVE const char* factLiveLoad(const char* description, const char* label) {
  try {
    auto robot = std::make_unique<app::LiveRobot>(app::sceneFromModelJson(description, label));
    nlohmann::json d = robot->describe();
    d["id"] = robots.size();
    robots.push_back(std::move(robot));
    return reply(d);
  } catch (const std::exception& e) {
    return failure(e);
  }
}

/// Robot `id` solved for a request {"values": [...], "model": "large" | "linear"}.
EMSCRIPTEN_KEEPALIVE const char* factLiveSolve(int id, const char* request) {
  try {
    if (id < 0 || static_cast<std::size_t>(id) >= robots.size() || !robots[static_cast<std::size_t>(id)])
      return reply(nlohmann::json{{"error", "no robot " + std::to_string(id)}});
    return reply(robots[static_cast<std::size_t>(id)]->solve(nlohmann::json::parse(request)));
  } catch (const std::exception& e) {
    return failure(e);
  }
}

/// Forgets robot `id` (its view was closed).
EMSCRIPTEN_KEEPALIVE void factLiveFree(int id) {
  if (id >= 0 && static_cast<std::size_t>(id) < robots.size()) robots[static_cast<std::size_t>(id)].reset();
}
}
