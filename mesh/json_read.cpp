#include "mesh/json_read_p.hpp"

#include <cmath>
#include <fmt/format.h>
#include <set>
#include <vector>

#include <sightline/error.hpp>

namespace sightline {
namespace {

// "number", "string", ... as nlohmann names them; integers and floats are both "number".
std::string type_of(const Json& value) { return value.type_name(); }

std::string describe(const Json& value) {
  if (value.is_number() || value.is_boolean() || value.is_null()) return value.dump();
  return type_of(value);
}

// Where the parser is, for naming a repeated key: each open object (with its keys so far) or
// array (with its elements so far).
class KeyTracker {
 public:
  explicit KeyTracker(const std::string& subject) : subject_(subject) {}

  // nlohmann keeps one value of a key written twice and drops the other without a word: a scene
  // or camera file with two "eye"s would be read as whichever came last.
  bool operator()(int, nlohmann::detail::parse_event_t event, const Json& parsed) {
    using Event = nlohmann::detail::parse_event_t;
    switch (event) {
      case Event::object_start: open_.push_back({false, 0, {}, {}}); break;
      case Event::array_start: open_.push_back({true, 0, {}, {}}); break;
      case Event::key: {
        Open& object = open_.back();
        object.key = parsed.get<std::string>();
        if (!object.keys.insert(object.key).second)
          throw Error(ErrorKind::FileFormat, subject_,
                      fmt::format("{}the key '{}' appears twice in one object (JSON keeps only one of them)",
                                  open_.size() > 1 ? enclosing_path() + ": " : "", object.key));
        break;
      }
      case Event::object_end:
      case Event::array_end:
        open_.pop_back();
        [[fallthrough]];
      case Event::value:
        if (!open_.empty() && open_.back().is_array) ++open_.back().elements;
        break;
    }
    return true;
  }

 private:
  struct Open {
    bool is_array;
    std::size_t elements;
    std::set<std::string> keys;
    std::string key;  // the latest key of an object
  };

  // The path of the innermost open object, as JsonField writes paths ("meshes[1].transform").
  std::string enclosing_path() const {
    std::string out;
    for (std::size_t i = 0; i + 1 < open_.size(); ++i)
      out += open_[i].is_array ? fmt::format("[{}]", open_[i].elements) : (out.empty() ? "" : ".") + open_[i].key;
    return out;
  }

  const std::string& subject_;
  std::vector<Open> open_;
};

}  // namespace

Json parse_json_text(const std::string& text, const std::string& subject) {
  try {
    return Json::parse(text, KeyTracker(subject));
  } catch (const Json::parse_error& e) {
    // Line and column of the byte where parsing stopped (e.byte counts from 1).
    const std::size_t stop = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < stop; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    // nlohmann's message after its own "[json.exception...] parse error at line L, column C: ".
    std::string what = e.what();
    const std::size_t at = what.find("column ");
    const std::size_t colon = at == std::string::npos ? std::string::npos : what.find(": ", at);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw Error(ErrorKind::FileFormat, subject, fmt::format("line {}, column {}: JSON {}", line, column, what));
  } catch (const Json::exception& e) {
    // E.g. "number overflow parsing '1e400'": no position is known; drop nlohmann's tag.
    std::string what = e.what();
    const std::size_t tag_end = what.find("] ");
    throw Error(ErrorKind::FileFormat, subject,
                "JSON " + (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
  }
}

void JsonField::fail(const std::string& what) const {
  throw Error(ErrorKind::FileFormat, *subject_, path_.empty() ? what : path_ + ": " + what);
}

void JsonField::wrong_type(const char* expected) const {
  fail(fmt::format("expected {}, got {}", expected, type_of(*value_)));
}

std::string JsonField::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void JsonField::expect_object(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) wrong_type(path_.empty() ? "a JSON object at the top level" : "an object");
  for (const auto& [key, value] : value_->items()) {
    bool known = false;
    for (const std::string_view a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    std::size_t i = 0;
    for (const std::string_view a : allowed)
      list += fmt::format("{}{}", i++ == 0 ? "" : (i == allowed.size() ? " or " : ", "), a);
    fail(fmt::format("unknown {}key '{}' (expected {})", path_.empty() ? "top-level " : "", key, list));
  }
}

JsonField JsonField::operator[](std::string_view key) const {
  return JsonField((*value_)[std::string(key)], child_path(key), *subject_);
}

JsonField JsonField::required(std::string_view key) const {
  if (!has(key)) fail(fmt::format("missing required key '{}'", key));
  return (*this)[key];
}

void JsonField::expect_array() const {
  if (!value_->is_array()) wrong_type("an array");
}

JsonField JsonField::at(std::size_t index) const {
  return JsonField((*value_)[index], fmt::format("{}[{}]", path_, index), *subject_);
}

double JsonField::number() const {
  if (!value_->is_number()) wrong_type("a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("the number is not finite");
  return v;
}

double JsonField::number_in(double low, double high) const {
  const double v = number();
  if (v < low || v > high) fail(fmt::format("{} is outside [{}, {}]", v, low, high));
  return v;
}

int JsonField::integer() const {
  if (!value_->is_number()) wrong_type("an integer");
  const double v = value_->get<double>();
  if (v != std::floor(v)) fail(fmt::format("expected an integer, got {}", describe(*value_)));
  if (!(v >= -2147483648.0 && v <= 2147483647.0))
    fail(fmt::format("{} is out of the integer range", describe(*value_)));
  return static_cast<int>(v);
}

std::string JsonField::string() const {
  if (!value_->is_string()) wrong_type("a string");
  std::string s = value_->get<std::string>();
  if (s.empty()) fail("must not be empty");
  return s;
}

glm::dvec3 JsonField::vec3() const {
  if (!value_->is_array()) wrong_type("an array of 3 numbers");
  if (value_->size() != 3) fail(fmt::format("expected 3 numbers, got {}", value_->size()));
  return {at(0).number(), at(1).number(), at(2).number()};
}

}  // namespace sightline
