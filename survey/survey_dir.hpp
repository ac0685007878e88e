// The survey's output directory:
//   survey.json  the plan (survey/survey_plan.hpp), written first: the identity of the survey
//   views.jsonl  the journal while running (finishing order), sorted by view index at the end
//   faces, faces.csv, and with cells pvs, pvs.csv: written at the end (survey/finalize.hpp)
//   report.md and its plots: written by the command
// Starting a survey in a directory that holds one resumes it when the plans are the same, and is
// refused otherwise, so that results of two commands are never mixed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "survey/journal.hpp"
#include "survey/survey_plan.hpp"

namespace sightline::survey {

inline constexpr const char* kPlanFile = "survey.json";
inline constexpr const char* kJournalFile = "views.jsonl";
inline constexpr const char* kFacesFile = "faces";
inline constexpr const char* kFacesCsvFile = "faces.csv";
inline constexpr const char* kFaceAreasCsvFile = "face_areas.csv";  // exact surveys
inline constexpr const char* kPvsFile = "pvs";
inline constexpr const char* kPvsCsvFile = "pvs.csv";

struct OpenedSurvey {
  JournalScan journal;
  std::vector<std::uint64_t> pending;  // view indices not recorded yet, ascending
  bool resumed = false;                // the directory held this survey already
};

// Creates the directory (and survey.json) or checks the one there, and removes the temporary files
// a run killed while finalizing left (".<name>.tmp<pid>", ".views.jsonl.sorted"). Throws
// Error(FileStale, "<dir>/survey.json", ...) when it holds another survey (naming the first
// difference; FileFormat when survey.json does not parse), Error(FileIo, "<dir>", ...) when it
// cannot be created, and what scan_journal throws.
OpenedSurvey open_survey_dir(const std::filesystem::path& dir, const SurveyPlan& plan);

}  // namespace sightline::survey
