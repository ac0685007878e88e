// The command-line spelling of anti-aliasing: "exact" or a sampling pattern name
// (core/sample_pattern.hpp: none, grid:N, jitter:N, random:N, halton:N).
#pragma once

#include <string>

#include <sightline/options.hpp>

namespace sightline::app {

// "exact" or a sampling name; throws Error(InvalidArgument, "--aa", ...) otherwise. The filter is left as given.
AntiAliasing parse_aa_method(const std::string& text);
std::string aa_method_name(const AntiAliasing& aa);

// True when the options ask for anything but the plain pixel-centre image.
bool is_antialiased(const AntiAliasing& aa);

}  // namespace sightline::app
