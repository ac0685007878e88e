// A one-line progress bar on stderr for long jobs, drawn from the library's Progress callback
// (sightline/progress.hpp): only when stderr is a terminal and the job has been running for more
// than a second, cleared at the end.
#pragma once

#include <cstdint>
#include <string>

#include <sightline/progress.hpp>

#include "core/clock.hpp"

namespace sightline::app {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();  // clears the line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // The callback to hand to the library: draws the bar, never cancels. Empty when stderr is not
  // a terminal, so the work then runs without reporting at all.
  Progress callback();

 private:
  void draw(std::uint64_t done, std::uint64_t total);

  std::string label_;
  StageClock::time_point start_;
  bool terminal_ = false;
  bool drawn_ = false;
};

}  // namespace sightline::app
