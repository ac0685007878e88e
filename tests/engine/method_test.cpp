#include <sightline/method.hpp>

#include <gtest/gtest.h>
#include <set>
#include <string>

namespace sightline {
namespace {

TEST(Method, EveryMethodHasOneNameThatParsesBack) {
  std::set<std::string> names;
  for (const Method m : all_methods()) {
    const std::string name(method_name(m));
    EXPECT_TRUE(names.insert(name).second) << name;
    ASSERT_TRUE(parse_method(name).has_value()) << name;
    EXPECT_EQ(*parse_method(name), m);
  }
  EXPECT_EQ(names.size(), 6u);
}

TEST(Method, TheOrderIsTheCommandsOrder) {
  std::string listed;
  for (const Method m : all_methods()) listed += std::string(method_name(m)) + " ";
  EXPECT_EQ(listed, "zbuffer raycast bsp depthsort scanline warnock ");
}

TEST(Method, UnknownAndMisspelledNamesAreNotMethods) {
  for (const char* name : {"", "ZBuffer", "z-buffer", "ray cast", "painter", "zbuffer "})
    EXPECT_FALSE(parse_method(name).has_value()) << name;
}

}  // namespace
}  // namespace sightline
