// The image I/O module (raster/image_io_module_p.hpp) seen from the command: without its module
// (SIGHTLINE_IMAGE_IO_MODULE naming one that is not there) the command still writes EXR files
// (OpenEXR is linked), and a PNG is refused with an error naming the file, never a crash.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

// Runs the command with the image I/O module looked for at `module` only, stdout and stderr together.
CommandRun run_with_module(const fs::path& module, const std::string& arguments, const fs::path& log) {
  const std::string command = "SIGHTLINE_IMAGE_IO_MODULE='" + module.string() + "' '" SIGHTLINE_BINARY "' " + arguments +
                              " >'" + log.string() + "' 2>&1 </dev/null";
  CommandRun run;
  const int status = std::system(command.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.output = text.str();
  return run;
}

TEST(ImageModuleProcess, WithoutTheModuleExrStillWorksAndPngIsAClearError) {
  const fs::path dir = fs::temp_directory_path() / ("sightline_image_module_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path module = dir / "libsightline_image_io.so";  // not there
  const std::string scene = "'" SIGHTLINE_SOURCE_DIR "/data/default/scene.json' --width 64 --height 48";

  const CommandRun exr = run_with_module(module, "render " + scene + " --aov '" + (dir / "f.exr").string() + "'", dir / "exr.log");
  EXPECT_EQ(exr.exit_code, 0) << exr.output;
  EXPECT_TRUE(fs::exists(dir / "f.exr"));

  const CommandRun png = run_with_module(module, "render " + scene + " --out '" + (dir / "f.png").string() + "'", dir / "png.log");
  EXPECT_EQ(png.exit_code, 1) << png.output;
  EXPECT_NE(png.output.find((dir / "f.png").string() + ": image I/O is unavailable"), std::string::npos) << png.output;
  EXPECT_NE(png.output.find("libsightline_image_io.so"), std::string::npos) << png.output;
  EXPECT_FALSE(fs::exists(dir / "f.png"));
  fs::remove_all(dir);
}

}  // namespace
