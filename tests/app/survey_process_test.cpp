// `sightline survey` as separate processes: killed midway and started again, and across processes
// with mpirun (skipped with a message when this build has no MPI or mpirun is missing). Every
// child is bounded in time.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/run_cli.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/survey_outputs.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using sightline::testing::ProcessResult;
using sightline::testing::survey_differences;

const std::string kScene = (sightline::testing::data_dir() / "default" / "scene.json").string();
const std::string kBinary = SIGHTLINE_BINARY;
const std::string kMpiexec = SIGHTLINE_MPIEXEC;  // "" when built without MPI

std::vector<std::string> mpirun(int processes, const std::vector<std::string>& args) {
  std::vector<std::string> cmd{kMpiexec};
  if (::geteuid() == 0) cmd.push_back("--allow-run-as-root");
  // Loopback only: the tests never need (or touch) a network.
  for (const char* a : {"--oversubscribe", "--mca", "btl", "self,tcp", "--mca", "btl_tcp_if_include", "lo", "--mca",
                        "oob_tcp_if_include", "lo", "-np"})
    cmd.push_back(a);
  cmd.push_back(std::to_string(processes));
  cmd.push_back(kBinary);
  cmd.insert(cmd.end(), args.begin(), args.end());
  return cmd;
}

std::uint64_t lines_in(const fs::path& file) {
  std::ifstream in(file);
  std::uint64_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

#define SL_REQUIRE_MPIRUN()                                                                              \
  do {                                                                                                   \
    if (kMpiexec.empty()) GTEST_SKIP() << "built without MPI (SIGHTLINE_MPI=OFF): the mpirun tests are skipped"; \
    if (!fs::exists(kMpiexec)) GTEST_SKIP() << kMpiexec << " is missing: the mpirun tests are skipped";    \
  } while (false)

class SurveyProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / (std::string("sightline_survey_process_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path path(const std::string& name) const { return dir_ / name; }

  // The same survey of the default scene (`flags` after --out) in this process into "one" and
  // under mpirun -np 2 into "mpi"; expects both to succeed with the same canonical files.
  ProcessResult survey_across_two_processes(const std::vector<std::string>& flags) {
    std::vector<std::string> local{"survey", kScene, "--out", path("one").string()}, mpi{"survey", kScene, "--out", path("mpi").string()};
    local.insert(local.end(), flags.begin(), flags.end());
    mpi.insert(mpi.end(), flags.begin(), flags.end());
    const sightline::testing::CliResult one = sightline::testing::run_sightline(local);
    EXPECT_EQ(one.status, 0) << one.err;
    const ProcessResult two = sightline::testing::run_process(mpirun(2, mpi), dir_, 120s);
    EXPECT_FALSE(two.timed_out);
    EXPECT_EQ(two.status, 0) << two.err;
    EXPECT_EQ(survey_differences(path("one"), path("mpi")), "");
    return two;
  }

  // The survey the kill tests interrupt: slow enough per view (a check each) to be caught midway.
  static std::vector<std::string> slow_survey(const fs::path& out) {
    return {"survey", kScene, "--out", out.string(), "--cells", "2,1,2", "--samples-per-cell", "6", "--test-points", "1",
            "--width", "96", "--height", "96", "--methods", "zbuffer,scanline", "--check", "--threads", "1"};
  }

  // The same survey in this process, uninterrupted.
  void reference(const fs::path& out) {
    std::vector<std::string> args = slow_survey(out);
    const sightline::testing::CliResult r = sightline::testing::run_sightline(args);
    ASSERT_EQ(r.status, 0) << r.err;
  }

  // Starts `cmd`, waits until the journal holds at least `records` lines, then SIGKILLs the process
  // chosen by `victim` (given the started pid). Returns the records journalled when it died.
  std::uint64_t kill_midway(const std::vector<std::string>& cmd, const fs::path& out, std::uint64_t records,
                            const std::function<pid_t(pid_t)>& victim) {
    const pid_t pid = sightline::testing::spawn_process(cmd, path("out.txt"), path("err.txt"));
    EXPECT_GT(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    pid_t target = -1;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << "the survey ended before it could be killed: " << sightline::testing::read_whole_file(path("err.txt"));
        return 0;
      }
      if (lines_in(out / "views.jsonl") >= records && (target = victim(pid)) > 0) break;
      std::this_thread::sleep_for(1ms);
    }
    EXPECT_GT(target, 0) << "no process to kill";
    EXPECT_EQ(::kill(target, SIGKILL), 0);
    const ProcessResult r = sightline::testing::wait_process(pid, 60s);
    EXPECT_FALSE(r.timed_out);
    EXPECT_NE(r.status, 0) << "the killed survey reported success";
    return lines_in(out / "views.jsonl");
  }

  // Kills rank `rank` of a 2-process run midway (mpirun then ends the other), runs the same job
  // again and compares with an uninterrupted run.
  void kill_rank_and_resume(int rank) {
    reference(path("ref"));
    const std::vector<std::string> cmd = mpirun(2, slow_survey(path("run")));
    const std::uint64_t journalled = kill_midway(cmd, path("run"), 20, [rank](pid_t mpirun_pid) -> pid_t {
      for (const pid_t child : sightline::testing::child_processes(mpirun_pid))
        if (sightline::testing::environment_of(child, "OMPI_COMM_WORLD_RANK") == std::to_string(rank)) return child;
      return -1;
    });
    EXPECT_LT(journalled, 4u * (6 + 1) * 6);
    const ProcessResult again = sightline::testing::run_process(cmd, dir_, 120s);
    ASSERT_FALSE(again.timed_out);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_NE(again.out.find(std::to_string(journalled) + " recorded before"), std::string::npos) << again.out;
    EXPECT_EQ(survey_differences(path("ref"), path("run")), "");
  }

  fs::path dir_;
};

constexpr std::uint64_t kSlowViews = 4 * (6 + 1) * 6;

TEST_F(SurveyProcess, KilledSurveyStartedAgainEndsAsAnUninterruptedOne) {
  reference(path("ref"));
  const std::vector<std::string> cmd = [&] {
    std::vector<std::string> c{kBinary};
    const auto a = slow_survey(path("run"));
    c.insert(c.end(), a.begin(), a.end());
    return c;
  }();
  const std::uint64_t journalled = kill_midway(cmd, path("run"), 20, [](pid_t pid) { return pid; });
  EXPECT_GE(journalled, 20u);
  EXPECT_LT(journalled, kSlowViews);
  const ProcessResult again = sightline::testing::run_process(cmd, dir_, 120s);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find(std::to_string(journalled) + " recorded before"), std::string::npos) << again.out;
  EXPECT_EQ(survey_differences(path("ref"), path("run")), "");
}

TEST_F(SurveyProcess, TwoMpiProcessesWriteTheFilesOfOne) {
  SL_REQUIRE_MPIRUN();
  const ProcessResult two = survey_across_two_processes({"--cells", "2,2,1", "--samples-per-cell", "3", "--width", "24", "--height",
                                                         "24", "--methods", "zbuffer,bsp"});
  EXPECT_NE(two.out.find("on 2 processes"), std::string::npos) << two.out;
  const std::string report = sightline::testing::read_whole_file(path("mpi") / "report.md");
  EXPECT_NE(report.find("bytes between processes"), std::string::npos);
}

TEST_F(SurveyProcess, TwoMpiProcessesWriteTheExactFilesOfOne) {
  SL_REQUIRE_MPIRUN();
  survey_across_two_processes({"--views", "8", "--width", "32", "--height", "24", "--exact"});
  EXPECT_TRUE(fs::exists(path("mpi") / "face_areas.csv"));
}

TEST_F(SurveyProcess, KilledWorkerRankStartedAgainEndsAsAnUninterruptedRun) {
  SL_REQUIRE_MPIRUN();
  kill_rank_and_resume(1);
}

TEST_F(SurveyProcess, KilledWriterRankStartedAgainEndsAsAnUninterruptedRun) {
  SL_REQUIRE_MPIRUN();
  kill_rank_and_resume(0);
}

TEST_F(SurveyProcess, MpiSetUpErrorStopsEveryRankWithOneMessage) {
  SL_REQUIRE_MPIRUN();
  const std::string missing = path("no_such_scene.ply").string();
  const ProcessResult r = sightline::testing::run_process(
      mpirun(2, {"survey", missing, "--out", path("s").string(), "--views", "4"}), dir_, 60s);
  ASSERT_FALSE(r.timed_out) << "a rank waited for ever";
  EXPECT_NE(r.status, 0);
  const std::string message = "sightline: error: " + missing;
  const std::size_t first = r.err.find(message);
  EXPECT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(message, first + 1), std::string::npos) << "reported more than once:\n" << r.err;
  EXPECT_FALSE(fs::exists(path("s")));
}

}  // namespace
}  // namespace sightline::app
