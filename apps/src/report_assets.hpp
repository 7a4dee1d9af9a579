// The report page's parts, built into the binary (apps/report/, and three.js r111 with its
// OrbitControls from Debian's libjs-three), so that a report never fetches anything.
#pragma once

#include <string>

namespace auvnav::apps::report_assets {

std::string page();            // report.html, with the marks the others replace
std::string style();           // report.css
std::string script();          // report.js
std::string three();           // three.min.js
std::string orbit_controls();  // examples/js/controls/OrbitControls.js

}  // namespace auvnav::apps::report_assets
