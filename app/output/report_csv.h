#pragma once
// The analysis tables as CSV files, for pandas and spreadsheets (`analyze --csv DIR`):
// written from the JSON report, so they say what it says, with units in the headers.

#include <map>
#include <string>

#include "app/output/report.h"

namespace app {

/// File name -> CSV text (RFC 4180, "\n" line ends, numbers in full precision):
/// constraints.csv, stiffness.csv (K_TW), freedom_space.csv (the PFS basis), afs.csv (each
/// active load's twist per unit load), motions.csv (Eq. 17 and the X'Y'Z' rows, by the
/// linear model and, where solved, the large-deflection one).
/// A CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csvField(const std::string& text);

std::map<std::string, std::string> analysisCsv(const Json& report);

/// Writes each of them into `dir` (made if missing), each file atomically.
void writeAnalysisCsv(const Json& report, const std::string& dir);

}  // namespace app
