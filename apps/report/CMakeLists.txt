# The figure script is compiled in, so `ltt report` needs no source tree at run time.
set(LTT_PLOT_SCRIPT_FILE ${PROJECT_SOURCE_DIR}/scripts/plot_report.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LTT_PLOT_SCRIPT_FILE})
file(READ ${LTT_PLOT_SCRIPT_FILE} LTT_PLOT_SCRIPT_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/plot_script_text.cc
     CONTENT "// Generated from scripts/plot_report.py at configure time; do not edit.\nnamespace ltt {\nextern const char* const kPlotScript;\nconst char* const kPlotScript = R\"ltt_py(@LTT_PLOT_SCRIPT_TEXT@)ltt_py\";\n}  // namespace ltt\n"
     @ONLY)
find_package(tomlplusplus REQUIRED)
ltt_library(ltt_report
  SOURCES report.cc report_common.cc teachers_section.cc advice_quality_section.cc
          teacher_selection_section.cc advice_distribution_section.cc perf_claims.cc
          figure_script.cc plot_data.cc generic_section.cc
          ${CMAKE_CURRENT_BINARY_DIR}/plot_script_text.cc
  DEPS ltt_registry ltt_store ltt_stats ltt_run_stats tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(ltt_report PUBLIC ${PROJECT_SOURCE_DIR}/apps)
