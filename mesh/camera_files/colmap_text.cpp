// COLMAP's text model files cameras.txt and images.txt, read as COLMAP's ReadCamerasText and
// ReadImagesText read them (src/colmap/scene/reconstruction_io_text.cc): blank lines and lines
// starting with '#' are skipped, and the line after an image's line is its POINTS2D line, whatever
// it holds. Unlike COLMAP, which keeps an image name only up to its first space, the name is the
// rest of the line, as COLMAP's writer wrote it.
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <optional>
#include <set>

#include <sightline/error.hpp>

#include "mesh/camera_files/colmap_model_p.hpp"
#include "mesh/text_scan_p.hpp"

namespace sightline::camera_files {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// The text's lines, trimmed, with 1-based numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}

  std::optional<std::string_view> next() {
    if (pos_ >= text_.size()) return std::nullopt;  // a final newline ends the last line, it starts none
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    const std::string_view line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    return trim(line);
  }
  // The next line that is neither blank nor a comment.
  std::optional<std::string_view> next_record() {
    for (;;) {
      const auto line = next();
      if (!line || (!line->empty() && line->front() != '#')) return line;
    }
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// Splits a line at blanks; the first `limit` tokens, the rest of the line in *rest when given.
std::vector<std::string_view> split(std::string_view line, std::size_t limit = std::numeric_limits<std::size_t>::max(),
                                    std::string_view* rest = nullptr) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (tokens.size() < limit) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    tokens.push_back(line.substr(start, i - start));
  }
  if (rest) *rest = trim(line.substr(i));
  return tokens;
}

// Reads the fields of one line, naming the line and the field in errors.
class LineFields {
 public:
  LineFields(const std::string& subject, std::size_t line) : subject_(subject), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorKind::FileFormat, subject_, fmt::format("line {}: {}", line_, what));
  }
  std::uint32_t id(std::string_view token, const char* field) const {
    std::int64_t v = 0;
    if (!parse_int64(token, v) || v < 0 || v > std::numeric_limits<std::uint32_t>::max())
      fail(fmt::format("{} must be an integer in [0, 4294967295], got {}", field, quote_token(token)));
    return static_cast<std::uint32_t>(v);
  }
  std::uint64_t side(std::string_view token, const char* field) const {
    std::int64_t v = 0;
    if (!parse_int64(token, v) || v <= 0) fail(fmt::format("{} must be a positive integer, got {}", field, quote_token(token)));
    return static_cast<std::uint64_t>(v);
  }
  double number(std::string_view token, const std::string& field) const {
    double v = 0.0;
    if (!parse_double(token, v) || !std::isfinite(v))
      fail(fmt::format("{} must be a finite number, got {}", field, quote_token(token)));
    return v;
  }

 private:
  const std::string& subject_;
  std::size_t line_;
};

}  // namespace

std::vector<ColmapCamera> parse_colmap_cameras_text(std::string_view text, const std::string& subject) {
  std::vector<ColmapCamera> cameras;
  std::set<std::uint32_t> ids;
  Lines lines(text);
  // One line per camera: CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[].
  while (const auto line = lines.next_record()) {
    const LineFields fields(subject, lines.number());
    const std::vector<std::string_view> tokens = split(*line);
    if (tokens.size() < 4) fields.fail("expected CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]");
    ColmapCamera camera;
    camera.id = fields.id(tokens[0], "CAMERA_ID");
    camera.model = colmap_model_by_name(tokens[1]);
    if (!camera.model) fields.fail(fmt::format("camera {}: unknown camera model {}", camera.id, quote_token(tokens[1])));
    camera.width = fields.side(tokens[2], "WIDTH");
    camera.height = fields.side(tokens[3], "HEIGHT");
    if (tokens.size() - 4 != camera.model->param_count)
      fields.fail(fmt::format("camera {}: camera model {} has {} parameters, got {}", camera.id, camera.model->name,
                              camera.model->param_count, tokens.size() - 4));
    for (std::size_t i = 4; i < tokens.size(); ++i)
      camera.params.push_back(fields.number(tokens[i], fmt::format("camera {} parameter {}", camera.id, i - 3)));
    if (!ids.insert(camera.id).second) fields.fail(fmt::format("camera id {} appears twice", camera.id));
    cameras.push_back(std::move(camera));
  }
  return cameras;
}

std::vector<ColmapImage> parse_colmap_images_text(std::string_view text, const std::string& subject) {
  std::vector<ColmapImage> images;
  std::set<std::uint32_t> ids;
  Lines lines(text);
  // Two lines per image: IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME, then POINTS2D[] as
  // (X, Y, POINT3D_ID).
  while (const auto line = lines.next_record()) {
    const LineFields fields(subject, lines.number());
    std::string_view name;
    const std::vector<std::string_view> tokens = split(*line, 9, &name);
    if (tokens.size() < 9 || name.empty()) fields.fail("expected IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME");
    ColmapImage image;
    image.id = fields.id(tokens[0], "IMAGE_ID");
    static constexpr const char* kPoseFields[] = {"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
    for (std::size_t i = 0; i < 4; ++i) image.q[i] = fields.number(tokens[1 + i], kPoseFields[i]);
    for (std::size_t i = 0; i < 3; ++i) image.t[i] = fields.number(tokens[5 + i], kPoseFields[4 + i]);
    image.camera_id = fields.id(tokens[8], "CAMERA_ID");
    image.name = std::string(name);
    if (!ids.insert(image.id).second) fields.fail(fmt::format("image id {} appears twice", image.id));

    // Check the POINTS2D line's shape: a file written without these lines would otherwise lose
    // every second image without a word.
    if (const auto points = lines.next()) {
      const std::vector<std::string_view> values = split(*points);
      const LineFields point_fields(subject, lines.number());
      if (values.size() % 3 != 0)
        point_fields.fail(fmt::format("image '{}': expected its POINTS2D line, (X, Y, POINT3D_ID) triples, got {} values",
                                      image.name, values.size()));
      for (const std::string_view value : values) (void)point_fields.number(value, "a POINTS2D value");
    }
    images.push_back(std::move(image));
  }
  return images;
}

}  // namespace sightline::camera_files
