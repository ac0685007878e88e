// Reading JSON input (scene and camera files): syntax errors with line and column, and typed
// access that names the JSON path of a bad field ("meshes[1].opacity: expected a number, got string").
// Private to mesh/: nlohmann::json stays out of the public headers.
#pragma once

#include <glm/vec3.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace sightline {

// Keys in file order: cameras are listed in the order they were written.
using Json = nlohmann::ordered_json;

// Parses JSON text. Throws Error(FileFormat, subject, "line L, column C: <what>") for a syntax
// error.
Json parse_json_text(const std::string& text, const std::string& subject);

// A value inside a parsed document, with its path for error messages. Cheap to copy; refers to
// the document, which must outlive it.
class JsonField {
 public:
  JsonField(const Json& value, std::string path, const std::string& subject)
      : value_(&value), path_(std::move(path)), subject_(&subject) {}

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }

  // Throws Error(FileFormat, subject, "<path>: <what>").
  [[noreturn]] void fail(const std::string& what) const;

  // Checks that this is an object whose keys are all in `allowed`.
  void expect_object(std::initializer_list<std::string_view> allowed) const;
  bool has(std::string_view key) const { return value_->contains(key); }
  JsonField operator[](std::string_view key) const;  // precondition: has(key)
  // A required key: fails with "missing required key" when absent.
  JsonField required(std::string_view key) const;

  void expect_array() const;
  std::size_t size() const { return value_->size(); }
  JsonField at(std::size_t index) const;

  double number() const;  // a finite number
  double number_in(double low, double high) const;
  int integer() const;         // an integer value that fits in int
  std::string string() const;  // a non-empty string
  glm::dvec3 vec3() const;     // an array of 3 finite numbers

 private:
  std::string child_path(std::string_view key) const;
  [[noreturn]] void wrong_type(const char* expected) const;

  const Json* value_;
  std::string path_;
  const std::string* subject_;
};

}  // namespace sightline
