#include "report_assets.hpp"

// Each file's bytes between two symbols, by the assembler's .incbin (the paths come from CMake,
// which rebuilds this file when one of them changes).
#define AUVNAV_EMBED(name, path)                                                                \
  __asm__(".section .rodata\n.balign 16\n.global " #name "_begin\n" #name                       \
          "_begin:\n.incbin \"" path "\"\n.global " #name "_end\n" #name "_end:\n.previous\n"); \
  extern "C" const char name##_begin[];                                                         \
  extern "C" const char name##_end[];

AUVNAV_EMBED(auvnav_report_page, AUVNAV_REPORT_PAGE)
AUVNAV_EMBED(auvnav_report_style, AUVNAV_REPORT_STYLE)
AUVNAV_EMBED(auvnav_report_script, AUVNAV_REPORT_SCRIPT)
AUVNAV_EMBED(auvnav_report_three, AUVNAV_THREE_JS)
AUVNAV_EMBED(auvnav_report_orbit, AUVNAV_THREE_ORBIT_CONTROLS)

namespace auvnav::apps::report_assets {

std::string page() {
  return {auvnav_report_page_begin, auvnav_report_page_end};
}
std::string style() {
  return {auvnav_report_style_begin, auvnav_report_style_end};
}
std::string script() {
  return {auvnav_report_script_begin, auvnav_report_script_end};
}
std::string three() {
  return {auvnav_report_three_begin, auvnav_report_three_end};
}
std::string orbit_controls() {
  return {auvnav_report_orbit_begin, auvnav_report_orbit_end};
}

}  // namespace auvnav::apps::report_assets
