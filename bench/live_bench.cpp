// The live robot's slider steps natively (app/web/live_robot.h), for bench/live.sh to set
// beside the same steps in WebAssembly (bench/live_bench.mjs) and in the page.
//   live_bench MODEL.json STEPS.json   -> {"steps": N, "ms_per_step": ..., "first_ms": ...}
// STEPS.json: {"model": "large", "values": [[...], ...]}, each row one solve's values in the
// scene's units; the first row (the start) is solved once, outside the timing.

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/model/model_json.h"
#include "app/web/live_robot.h"

namespace {
std::string slurp(const char* path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: live_bench MODEL.json STEPS.json\n";
    return 2;
  }
  app::LiveRobot robot(app::sceneFromModelJson(slurp(argv[1]), argv[1]));
  const nlohmann::json plan = nlohmann::json::parse(slurp(argv[2]));
  const auto request = [&](const nlohmann::json& values) { return nlohmann::json{{"values", values}, {"model", plan["model"]}}; };
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  robot.solve(request(plan["values"][0]));
  const double first = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::size_t converged = 0;
  t0 = Clock::now();
  for (std::size_t k = 1; k < plan["values"].size(); ++k) converged += robot.solve(request(plan["values"][k]))["converged"].get<bool>();
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  const std::size_t n = plan["values"].size() - 1;
  std::cout << nlohmann::json{{"steps", n}, {"converged", converged}, {"ms_per_step", ms / double(n)}, {"first_ms", first}}.dump() << "\n";
  return converged == n ? 0 : 1;
}
