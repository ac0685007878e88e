// A command-line usage error: the command exits with status 2 for these (app/cli.cpp).
#pragma once

#include <stdexcept>

namespace sightline::app {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sightline::app
