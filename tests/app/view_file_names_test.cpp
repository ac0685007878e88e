// distinct_view_file_names: one file name per view, safe inside a folder and distinct.
#include "app/view_file_names.hpp"

#include <gtest/gtest.h>
#include <set>

namespace sightline::app {
namespace {

using Names = std::vector<std::string>;

TEST(ViewFileNames, BaseNamesWhereTheyAreDistinct) {
  EXPECT_EQ(distinct_view_file_names({"cams/front.json", "main", "sphere03", "img 1.jpg", ".hidden", ""}),
            (Names{"front", "main", "sphere03", "img_1", "_hidden", "view"}));
}

TEST(ViewFileNames, WholeNamesWhereBaseNamesMeet) {
  EXPECT_EQ(distinct_view_file_names({"left/0001.jpg", "right/0001.jpg", "left/0002.jpg"}),
            (Names{"left_0001", "right_0001", "0002"}));
}

TEST(ViewFileNames, NumberedWhereEvenWholeNamesMeet) {
  const Names names = distinct_view_file_names({"a/x.jpg", "a_x.png", "a/x.png", "a/x.jpg"});
  EXPECT_EQ(names, (Names{"a_x", "a_x-2", "a_x-3", "a_x-4"}));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

}  // namespace
}  // namespace sightline::app
