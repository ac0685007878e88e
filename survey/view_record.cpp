#include "survey/view_record.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sightline/error.hpp>

#include "survey/id_codec.hpp"
#include "survey/json_message.hpp"

namespace sightline::survey {
namespace {

using Json = nlohmann::ordered_json;

Json vec3_json(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }
glm::dvec3 vec3_from(const Json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

Json camera_json(const Camera& c) {
  Json j;
  j["eye"] = vec3_json(c.eye);
  j["target"] = vec3_json(c.target);
  j["up"] = vec3_json(c.up);
  j["fov_y_deg"] = c.fov_y_deg;
  j["width"] = c.width;
  j["height"] = c.height;
  j["near"] = c.near;
  j["far"] = c.far;
  if (const auto& k = c.pinhole) {
    j["fx"] = k->fx;
    j["fy"] = k->fy;
    j["cx"] = k->cx;
    j["cy"] = k->cy;
    j["pixel_centers"] = pixel_centers_name(k->pixel_centers);
  }
  if (const auto& d = c.distortion)
    j["distortion"] = {{"model", distortion_model_name(d->model)}, {"k1", d->k1}, {"k2", d->k2}, {"k3", d->k3}, {"k4", d->k4},
                       {"k5", d->k5}, {"k6", d->k6}, {"p1", d->p1}, {"p2", d->p2}};
  if (const auto& o = c.orthographic) j["orthographic"] = {{"pixel_size", o->pixel_size}};
  return j;
}

Camera camera_from(const Json& j) {
  Camera c;
  c.eye = vec3_from(j.at("eye"));
  c.target = vec3_from(j.at("target"));
  c.up = vec3_from(j.at("up"));
  c.fov_y_deg = j.at("fov_y_deg").get<double>();
  c.width = j.at("width").get<int>();
  c.height = j.at("height").get<int>();
  c.near = j.at("near").get<double>();
  c.far = j.at("far").get<double>();
  if (j.contains("fx")) {
    Pinhole k;
    k.fx = j.at("fx").get<double>();
    k.fy = j.at("fy").get<double>();
    k.cx = j.at("cx").get<double>();
    k.cy = j.at("cy").get<double>();
    k.pixel_centers = j.at("pixel_centers").get<std::string>() == "half" ? PixelCenters::Half : PixelCenters::Integer;
    c.pinhole = k;
  }
  if (j.contains("distortion")) {
    const Json& d = j.at("distortion");
    Distortion lens;
    lens.model = d.at("model").get<std::string>() == "fisheye" ? Distortion::Model::Fisheye : Distortion::Model::OpenCv;
    lens.k1 = d.at("k1").get<double>(), lens.k2 = d.at("k2").get<double>(), lens.k3 = d.at("k3").get<double>();
    lens.k4 = d.at("k4").get<double>(), lens.k5 = d.at("k5").get<double>(), lens.k6 = d.at("k6").get<double>();
    lens.p1 = d.at("p1").get<double>(), lens.p2 = d.at("p2").get<double>();
    c.distortion = lens;
  }
  if (j.contains("orthographic")) c.orthographic = Orthographic{j.at("orthographic").at("pixel_size").get<double>()};
  return c;
}

ViewKind kind_from(const std::string& s, const std::string& subject) {
  for (const ViewKind k : {ViewKind::Sphere, ViewKind::Camera, ViewKind::Sample, ViewKind::Test})
    if (s == view_kind_name(k)) return k;
  throw Error(ErrorKind::FileFormat, subject, fmt::format("unknown view kind '{}'", s));
}

int face_from(const std::string& s, const std::string& subject) {
  for (int f = 0; f < kCubeFaces; ++f)
    if (s == cube_face_name(f)) return f;
  throw Error(ErrorKind::FileFormat, subject, fmt::format("unknown cube face '{}'", s));
}

// Areas as float32, little-endian, base64: 4 bytes an id (a double's digits in JSON would be ~20).
std::string encode_areas(const std::vector<float>& areas) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(areas.size() * 4);
  for (const float a : areas) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(a);
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
  }
  return base64_encode(bytes);
}

std::vector<float> decode_areas(std::string_view text, std::size_t count, const std::string& subject) {
  const std::vector<std::uint8_t> bytes = base64_decode(text, subject);
  if (bytes.size() != count * 4)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("{} bytes of areas for {} visible triangles", bytes.size(), count));
  std::vector<float> areas(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t bits = 0;
    for (int k = 0; k < 4; ++k) bits |= std::uint32_t{bytes[4 * i + static_cast<std::size_t>(k)]} << (8 * k);
    areas[i] = std::bit_cast<float>(bits);
    if (!(std::isfinite(areas[i]) && areas[i] > 0.0f))
      throw Error(ErrorKind::FileFormat, subject, fmt::format("visible area {} of id {} is not a positive number", areas[i], i));
  }
  return areas;
}

// Cuts `"key":"<value>"`'s value out of the line (into *value; the line keeps `"key":""`): the id
// and area strings are most of a record's bytes, and the JSON parser need not read them. A base64
// string holds no quote or escape, so it ends at the next quote; the key cannot occur inside
// another string, where its quotes would be escaped.
// `storage` holds the shortened line, which `value` of a later cut may point into: one each.
void cut_string_value(std::string_view& line, std::string_view name, std::string& storage, std::string_view* value,
                      const std::string& subject) {
  const std::string key = fmt::format("\"{}\":\"", name);
  const std::size_t at = line.find(key);
  if (at == std::string_view::npos) return;
  const std::size_t begin = at + key.size(), end = line.find('"', begin);
  if (end == std::string_view::npos) throw Error(ErrorKind::FileFormat, subject, fmt::format("not a JSON record: the {} string does not end", name));
  *value = line.substr(begin, end - begin);
  std::string cut;
  cut.reserve(line.size() - value->size());
  cut.append(line.substr(0, begin)).append(line.substr(end));
  storage = std::move(cut);
  line = storage;
}

Json exact_json(const ExactResult& e) {
  Json j;
  j["visible_triangles"] = e.visible_triangles;
  j["visible_px2"] = e.visible_px2;
  j["error_bound_px2"] = e.error_bound_px2;
  j["ids"] = base64_encode(encode_ids(e.ids));
  j["areas"] = encode_areas(e.areas_px2);
  return j;
}

Json method_json(const MethodResult& m, bool first) {
  Json j;
  j["method"] = std::string(method_name(m.method));
  j["covered_pixels"] = m.covered_pixels;
  j["visible_triangles"] = m.visible_triangles;
  if (first) {
    j["ids"] = base64_encode(encode_ids(m.ids));
  } else {
    j["only_here"] = m.only_here;
    j["only_first"] = m.only_first;
  }
  if (m.check) {
    j["check"] = {{"agree", m.check->agree}, {"edge", m.check->edge}, {"depth_tie", m.check->depth_tie},
                  {"error", m.check->error}, {"depth_rel_max", m.check->depth_rel_max}};
  }
  return j;
}

}  // namespace

std::string record_to_line(const ViewRecord& r) {
  Json j;
  j["view"] = r.index;  // first: record_index reads it without parsing the line
  j["kind"] = view_kind_name(r.kind);
  j["name"] = r.name;
  if (r.kind == ViewKind::Camera) j["line"] = r.line;
  if (r.kind == ViewKind::Sample || r.kind == ViewKind::Test) {
    j["cell"] = r.cell;
    j["point"] = r.point;
    j["face"] = cube_face_name(r.face);
  }
  if (r.failed()) {
    j["error"] = r.error;
  } else {
    j["camera"] = camera_json(r.camera);
    if (r.exact) j["exact"] = exact_json(*r.exact);
    Json methods = Json::array();
    for (std::size_t i = 0; i < r.methods.size(); ++i) methods.push_back(method_json(r.methods[i], i == 0 && !r.exact));
    j["methods"] = std::move(methods);
  }
  Json timing;
  timing["ms"] = r.ms;
  if (r.reference_ms > 0.0) timing["reference_ms"] = r.reference_ms;
  if (r.exact) timing["exact_ms"] = r.exact->ms;
  for (const MethodResult& m : r.methods) timing[std::string(method_name(m.method)) + "_ms"] = m.ms;
  j["timing"] = std::move(timing);
  return j.dump();
}

ViewRecord record_from_line(std::string_view line, const std::string& subject, bool decode_ids) {
  std::string_view ids_text, areas_text;
  std::string storage_ids, storage_areas;
  cut_string_value(line, "ids", storage_ids, &ids_text, subject);
  cut_string_value(line, "areas", storage_areas, &areas_text, subject);
  Json j;
  try {
    j = Json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 14: ..." without
    // its tag and the line (a record is one line, named by the subject).
    std::string what = without_json_tag(e);
    if (const std::size_t column = what.find("column "); what.rfind("parse error at line 1, ", 0) == 0 && column != std::string::npos)
      what = what.substr(column);
    throw Error(ErrorKind::FileFormat, subject, "not a JSON record: " + what);
  }
  ViewRecord r;
  try {
    r.index = j.at("view").get<std::uint64_t>();
    r.kind = kind_from(j.at("kind").get<std::string>(), subject);
    r.name = j.at("name").get<std::string>();
    if (r.kind == ViewKind::Camera) r.line = j.at("line").get<std::uint32_t>();
    if (r.kind == ViewKind::Sample || r.kind == ViewKind::Test) {
      r.cell = j.at("cell").get<std::uint64_t>();
      r.point = j.at("point").get<std::uint32_t>();
      r.face = face_from(j.at("face").get<std::string>(), subject);
    }
    if (j.contains("error")) {
      r.error = j.at("error").get<std::string>();
      if (r.error.empty()) throw Error(ErrorKind::FileFormat, subject, "an empty error message");
    } else {
      r.camera = camera_from(j.at("camera"));
      if (j.contains("exact")) {
        const Json& ej = j.at("exact");
        ExactResult e;
        e.visible_triangles = ej.at("visible_triangles").get<std::uint64_t>();
        e.visible_px2 = ej.at("visible_px2").get<double>();
        e.error_bound_px2 = ej.at("error_bound_px2").get<double>();
        if (!ej.at("ids").get_ref<const std::string&>().empty() || !ej.at("areas").get_ref<const std::string&>().empty() ||
            ids_text.empty() != (e.visible_triangles == 0) || areas_text.empty() != (e.visible_triangles == 0))
          throw Error(ErrorKind::FileFormat, subject, "the exact set's ids and areas are not where a record keeps them");
        if (decode_ids) {
          e.ids = survey::decode_ids(base64_decode(ids_text, subject), subject);
          if (e.ids.size() != e.visible_triangles)
            throw Error(ErrorKind::FileFormat, subject, fmt::format("{} ids for {} visible triangles", e.ids.size(), e.visible_triangles));
          e.areas_px2 = decode_areas(areas_text, e.ids.size(), subject);
        }
        r.exact = std::move(e);
      } else if (!areas_text.empty()) {
        throw Error(ErrorKind::FileFormat, subject, "areas without an exact set");
      }
      const Json& methods = j.at("methods");
      if (!methods.is_array() || methods.empty()) throw Error(ErrorKind::FileFormat, subject, "no methods");
      for (std::size_t i = 0; i < methods.size(); ++i) {
        const Json& mj = methods[i];
        MethodResult m;
        const auto method = parse_method(mj.at("method").get<std::string>());
        if (!method) throw Error(ErrorKind::FileFormat, subject, fmt::format("unknown method '{}'", mj.at("method").get<std::string>()));
        m.method = *method;
        m.covered_pixels = mj.at("covered_pixels").get<std::uint64_t>();
        m.visible_triangles = mj.at("visible_triangles").get<std::uint64_t>();
        if (i == 0 && !r.exact) {
          if (!mj.at("ids").get_ref<const std::string&>().empty() || ids_text.empty() != (m.visible_triangles == 0))
            throw Error(ErrorKind::FileFormat, subject, "the first method's ids are not where a record keeps them");
          if (decode_ids) {
            m.ids = survey::decode_ids(base64_decode(ids_text, subject), subject);
            if (m.ids.size() != m.visible_triangles)
              throw Error(ErrorKind::FileFormat, subject, fmt::format("{} ids for {} visible triangles", m.ids.size(), m.visible_triangles));
          }
        } else {
          m.only_here = mj.at("only_here").get<std::uint64_t>();
          m.only_first = mj.at("only_first").get<std::uint64_t>();
        }
        if (mj.contains("check")) {
          const Json& c = mj.at("check");
          m.check = CheckCounts{c.at("agree").get<std::uint64_t>(), c.at("edge").get<std::uint64_t>(),
                                c.at("depth_tie").get<std::uint64_t>(), c.at("error").get<std::uint64_t>(),
                                c.at("depth_rel_max").get<double>()};
        }
        r.methods.push_back(std::move(m));
      }
    }
    const Json& timing = j.at("timing");
    r.ms = timing.at("ms").get<double>();
    r.reference_ms = timing.value("reference_ms", 0.0);
    if (r.exact) r.exact->ms = timing.value("exact_ms", 0.0);
    for (MethodResult& m : r.methods) m.ms = timing.value(std::string(method_name(m.method)) + "_ms", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorKind::FileFormat, subject, "not a complete view record: " + without_json_tag(e));
  }
  return r;
}

const std::vector<std::uint32_t>& counted_ids(const ViewRecord& record) {
  if (record.exact) return record.exact->ids;
  return record.methods.front().ids;
}

std::optional<std::uint64_t> record_index(std::string_view line) {
  constexpr std::string_view prefix = "{\"view\":";
  if (!line.starts_with(prefix)) return std::nullopt;
  const char* begin = line.data() + prefix.size();
  const char* end = line.data() + line.size();
  std::uint64_t index = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, index);
  if (ec != std::errc{} || ptr == begin || ptr == end || (*ptr != ',' && *ptr != '}')) return std::nullopt;
  return index;
}

}  // namespace sightline::survey
