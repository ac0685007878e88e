// The canonical content of a survey directory, for comparing runs: every canonical file as it is,
// and views.jsonl with each record's "timing" removed (wall clock differs from run to run).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace sightline::testing {

inline std::map<std::string, std::string> canonical_survey_files(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const char* name : {"survey.json", "faces", "faces.csv", "face_areas.csv", "pvs", "pvs.csv"}) {
    if (!std::filesystem::exists(dir / name)) continue;
    std::stringstream s;
    s << std::ifstream(dir / name, std::ios::binary).rdbuf();
    files[name] = s.str();
  }
  std::ifstream in(dir / "views.jsonl");
  std::string records;
  for (std::string line; std::getline(in, line);) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("timing");
    records += j.dump() + "\n";
  }
  files["views.jsonl"] = records;
  return files;
}

// "" when both directories hold the same canonical files, else the names that differ.
inline std::string survey_differences(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto fa = canonical_survey_files(a), fb = canonical_survey_files(b);
  std::string out;
  for (const auto& [name, text] : fa)
    if (!fb.count(name) || fb.at(name) != text) out += name + " ";
  for (const auto& [name, text] : fb)
    if (!fa.count(name)) out += name + "(only in " + b.string() + ") ";
  return out;
}

}  // namespace sightline::testing
