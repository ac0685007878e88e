#include "app/progress_bar.hpp"

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace sightline::app {

ProgressBar::ProgressBar(std::string label, std::function<std::pair<std::uint64_t, std::uint64_t>()> poll)
    : label_(std::move(label)), poll_(std::move(poll)) {
  if (::isatty(::fileno(stderr))) thread_ = std::thread([this] { run(); });
}

ProgressBar::~ProgressBar() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (drawn_) std::fprintf(stderr, "\r\033[K");
}

void ProgressBar::run() {
  using namespace std::chrono_literals;
  std::unique_lock lock(mutex_);
  // Quiet for the first second: short jobs never show a bar.
  if (wake_.wait_for(lock, 1s, [this] { return stop_; })) return;
  do {
    const auto [done, total] = poll_();
    const double fraction = total ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total)) : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% (%llu of %llu)\033[K", label_.c_str(), filled,
                 "==============================", kWidth - filled, "", static_cast<int>(fraction * 100.0),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
    std::fflush(stderr);
    drawn_ = true;
  } while (!wake_.wait_for(lock, 100ms, [this] { return stop_; }));
}

}  // namespace sightline::app
