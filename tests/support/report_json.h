#pragma once
// Reading factstudio's JSON reports in tests.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace testing {

/// The motion called `name` in an analysis report; fails the test when there is none.
inline const nlohmann::json& motionNamed(const nlohmann::json& report, const std::string& name) {
  for (const nlohmann::json& m : report["motions"])
    if (m["name"] == name) return m;
  FAIL("no motion named " << name);
  throw;
}

}  // namespace testing
