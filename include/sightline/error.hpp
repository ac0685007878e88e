// The errors Sightline throws. Every error a user can cause (a file, an option, a camera, a BSP
// file) is a sightline::Error whose what() reads "<subject>: <detail>", the subject naming the file
// or the option field; the library never prints and never exits.
#pragma once

#include <stdexcept>
#include <string>

namespace sightline {

// A user-facing error about one subject (a file path, an option field such as
// "RenderOptions::subpixel_bits"): what() is "<subject>: <detail>".
class Error : public std::runtime_error {
 public:
  Error(std::string subject, std::string detail)
      : std::runtime_error(subject.empty() ? detail : subject + ": " + detail),
        subject_(std::move(subject)),
        detail_(std::move(detail)) {}

  const std::string& subject() const { return subject_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string subject_;
  std::string detail_;
};

// Long work stopped because its progress callback returned false (sightline/progress.hpp).
class Cancelled : public Error {
 public:
  explicit Cancelled(std::string what_was_running) : Error(std::move(what_was_running), "cancelled") {}
};

// A broken internal invariant: a bug in Sightline, never the user's input.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace sightline
