#include "app/output_file.hpp"

#include <fstream>
#include <system_error>
#include <unistd.h>

#include <sightline/error.hpp>

namespace sightline::app {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path(), error);
  if (error) throw Error(path.string(), "cannot create the output directory: " + error.message());
  fs::path temp = path;
  std::string temp_name = ".";
  temp_name += path.filename().string();
  temp_name += ".tmp";
  temp_name += std::to_string(::getpid());
  temp.replace_filename(temp_name);
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      fs::remove(temp, error);
      throw Error(path.string(), "cannot write the file");
    }
  }
  fs::rename(temp, path, error);
  if (error) {
    fs::remove(temp, error);
    throw Error(path.string(), "cannot move the finished file into place");
  }
}

}  // namespace sightline::app
