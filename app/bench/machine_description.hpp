// One line naming the machine a benchmark ran on: CPU model, logical cores (and the threads TBB
// uses), memory, OS, the rasterizer's instruction set, compiler and build type.
#pragma once

#include <string>

namespace sightline::bench {

std::string describe_machine();

}  // namespace sightline::bench
