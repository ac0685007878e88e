#include "app/progress_bar.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace sightline::app {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), start_(StageClock::now()), terminal_(::isatty(::fileno(stderr)) != 0) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fprintf(stderr, "\r\033[K");
}

Progress ProgressBar::callback() {
  if (!terminal_) return {};
  return [this](std::uint64_t done, std::uint64_t total) {
    draw(done, total);
    return true;
  };
}

void ProgressBar::draw(std::uint64_t done, std::uint64_t total) {
  if (elapsed_ms(start_) < 1000.0) return;  // quiet for the first second: short jobs never show a bar
  const double fraction = total ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total)) : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% (%llu of %llu)\033[K", label_.c_str(), filled, "==============================",
               kWidth - filled, "", static_cast<int>(fraction * 100.0), static_cast<unsigned long long>(done),
               static_cast<unsigned long long>(total));
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace sightline::app
