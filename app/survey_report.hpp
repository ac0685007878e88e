// report.md of a survey: the run (processes, threads, time, views per second, bytes sent), totals
// per method, failures, per-face visibility (a table and a plot), and with cells the PVS sizes and
// the sampled PVS's accuracy against samples per cell and run time (a table and two plots).
// report.md is not canonical: it holds wall-clock figures.
#pragma once

#include <filesystem>

#include "app/survey_setup.hpp"

namespace sightline::app {

// Writes <dir>/report.md and its PNG plots (with gnuplot; without it the report says so and a
// message goes to stderr). Throws Error(FileIo, path, ...) when a file cannot be
// written.
void write_survey_report(const std::filesystem::path& dir, const PreparedSurvey& prepared, const survey::SurveyResult& result);

}  // namespace sightline::app
