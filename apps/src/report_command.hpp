// `auvnav report DIR`: a comparison (or one run) as one self-contained HTML page (docs/outputs.md).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

struct ReportOptions {
  std::string dir;  // the --out folder of auvnav compare
  std::string out;  // default DIR/report.html
};

void add_report_command(CLI::App& app, ReportOptions& options);

// Writes the report (temporary file, then rename) and prints its size. Returns 0, or 1 with a
// message naming the file, and the line or key, of a folder that is not a whole comparison.
int run_report_command(const ReportOptions& options);

}  // namespace auvnav::apps
