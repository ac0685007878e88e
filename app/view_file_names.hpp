// File names for one output per view (the check's difference images), distinct even where views'
// names share a base name: a COLMAP model's "left/0001.jpg" and "right/0001.jpg" once wrote one
// file, the second view's image over the first's.
#pragma once

#include <string>
#include <vector>

namespace sightline::app {

// For each of `views` (camera file paths, camera names, sphereNN, frame paths), a name safe as a
// file name directly inside a folder: its base name without the extension, characters other than
// letters, digits, '-', '_' and '.' as '_' (a leading '.' too); where two views share that, their
// whole names so treated ("left_0001"); where even those meet, "-2", "-3", ... after the later ones.
std::vector<std::string> distinct_view_file_names(const std::vector<std::string>& views);

}  // namespace sightline::app
