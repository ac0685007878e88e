#include "survey/survey_dir.hpp"

#include <fmt/format.h>
#include <fstream>

#include <sightline/error.hpp>

#include "survey/json_message.hpp"
#include "survey/survey_files.hpp"
#include "survey/view_set.hpp"

namespace sightline::survey {

OpenedSurvey open_survey_dir(const std::filesystem::path& dir, const SurveyPlan& plan) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir))
    throw Error(ErrorKind::FileIo, dir.string(), "cannot create the output directory: " + error.message());

  OpenedSurvey opened;
  const fs::path plan_path = dir / kPlanFile, journal_path = dir / kJournalFile;
  const std::string plan_subject = plan_path.string();
  if (fs::exists(plan_path)) {
    nlohmann::ordered_json json;
    try {
      json = nlohmann::ordered_json::parse(std::ifstream(plan_path));
    } catch (const nlohmann::json::exception& e) {
      throw Error(ErrorKind::FileFormat, plan_subject, "not a survey plan: " + without_json_tag(e));
    }
    const std::string difference = plan_difference(plan_from_json(json, plan_subject), plan);
    if (!difference.empty())
      throw Error(ErrorKind::FileStale, plan_subject,
                  fmt::format("the directory holds a survey made with another command ({}); give another "
                              "--out or delete {} to start over",
                              difference, dir.string()));
    opened.resumed = true;
  } else {
    if (fs::exists(journal_path))
      throw Error(ErrorKind::FileStale, journal_path.string(),
                  fmt::format("a journal without its {}: not a survey directory; give another "
                              "--out or delete {}",
                              kPlanFile, dir.string()));
    write_file_atomically(plan_path, plan_to_json(plan, false).dump(2) + "\n");
  }

  // Temporary files of a run killed while finalizing (the finished files are renamed into place,
  // so these are never results): removed, so that the directory holds only what it documents.
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") && (name.find(".tmp") != std::string::npos || name.ends_with(".sorted")) && entry.is_regular_file())
      fs::remove(entry.path(), error);
  }

  const std::uint64_t views = view_count(plan);
  // Each record's camera must be its view's: a record spliced in from another survey of this
  // scene (the plan matches) would otherwise be counted as this one's.
  const ViewSet set(plan);
  opened.journal = scan_journal(journal_path, views, [&](const ViewRecord& r, const std::string& subject) {
    if (r.failed()) return;
    const ViewSpec spec = set.view(r.index);
    if (!spec.error.empty() || r.camera == spec.camera) return;
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("view {}'s camera (eye {:.9g}, {:.9g}, {:.9g}) is not this survey's view {} (eye {:.9g}, {:.9g}, "
                            "{:.9g}): a record of another survey?",
                            r.index, r.camera.eye.x, r.camera.eye.y, r.camera.eye.z, r.index, spec.camera.eye.x, spec.camera.eye.y,
                            spec.camera.eye.z));
  });
  opened.pending.reserve(views - opened.journal.records);
  for (std::uint64_t i = 0; i < views; ++i)
    if (!opened.journal.done[i]) opened.pending.push_back(i);
  return opened;
}

}  // namespace sightline::survey
