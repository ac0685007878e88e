// A one-line progress bar on stderr for long jobs: drawn only when stderr is a terminal and the
// job has been running for more than a second, redrawn ten times a second, cleared at the end.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace sightline::app {

class ProgressBar {
 public:
  // poll() returns (done, total) and is called from the bar's own thread.
  ProgressBar(std::string label, std::function<std::pair<std::uint64_t, std::uint64_t>()> poll);
  ~ProgressBar();  // stops the thread and clears the line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

 private:
  void run();

  std::string label_;
  std::function<std::pair<std::uint64_t, std::uint64_t>()> poll_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool drawn_ = false;
  std::thread thread_;
};

}  // namespace sightline::app
