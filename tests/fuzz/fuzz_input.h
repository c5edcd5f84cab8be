#pragma once
// Shared by the fuzz harnesses: what counts as a finding. A harness feeds an input to the
// code a user's file reaches; a user's mistake must come back as one of the tool's own
// errors (SceneError, UnitError, MechanismError, MeshImportError: exit 2 in factstudio),
// and anything else that escapes is a finding: abort, so libFuzzer keeps the input.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace fuzzing {

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "finding: %s\n", what);
  std::abort();
}

/// Runs `body`; the tool's own error types are fine, anything else is a finding.
template <class... UserErrors, class Body>
void run(Body&& body) {
  try {
    body();
  } catch (const std::exception& e) {
    if ((dynamic_cast<const UserErrors*>(&e) || ...)) return;
    finding(e.what());
  } catch (...) {
    finding("a non-standard exception");
  }
}

}  // namespace fuzzing
