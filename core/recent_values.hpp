// The last few values of an expensive function, shared between threads, the most recently used
// first: a lens's undistorted samples, say, which every frame of one calibrated camera reuses.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace sightline {

template <class T>
class RecentValues {
 public:
  explicit RecentValues(std::size_t capacity) : capacity_(capacity) {}

  // The kept value for which fits(value) holds, else make() kept in place of the least recently
  // used. make() runs outside the lock (on all threads, if it likes), so two callers wanting the
  // same new value at once may both make it; either is kept.
  template <class Fits, class Make>
  std::shared_ptr<const T> find_or_make(Fits&& fits, Make&& make) const {
    {
      const std::lock_guard lock(mutex_);
      for (auto it = values_.begin(); it != values_.end(); ++it)
        if (fits(**it)) {
          std::rotate(values_.begin(), it, it + 1);
          return values_.front();
        }
    }
    auto made = std::make_shared<const T>(make());
    const std::lock_guard lock(mutex_);
    values_.insert(values_.begin(), made);
    if (values_.size() > capacity_) values_.pop_back();
    return made;
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  mutable std::vector<std::shared_ptr<const T>> values_;
};

}  // namespace sightline
