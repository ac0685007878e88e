#include "survey/finalize.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <limits>

#include <sightline/error.hpp>

#include "survey/journal.hpp"
#include "survey/survey_dir.hpp"
#include "survey/survey_files.hpp"

namespace sightline::survey {
namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kNever = std::numeric_limits<std::uint32_t>::max();

struct LineSpan {
  std::uint64_t offset = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t length = 0;
  std::uint64_t line = 0;
};

// Pass 1: where each view's line is, from the index at its start (the journal was validated when
// the survey was opened and every line since was written by record_to_line).
std::vector<LineSpan> locate_records(std::string_view text, std::uint64_t views, const std::string& path) {
  std::vector<LineSpan> where(views);
  std::uint64_t line = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) break;  // a torn last line is not a record
    ++line;
    const auto index = record_index(text.substr(at, end - at));
    if (!index || *index >= views) throw Error(ErrorKind::FileFormat, fmt::format("{}:{}", path, line), "not a record of this survey");
    if (where[*index].length != 0)
      throw Error(ErrorKind::FileFormat, fmt::format("{}:{}", path, line), fmt::format("view {} is recorded twice", *index));
    where[*index] = {at, end - at + 1, line};
    at = end + 1;
  }
  for (std::uint64_t i = 0; i < views; ++i)
    if (where[i].length == 0)
      throw Error(ErrorKind::FileFormat, path,
                  fmt::format("view {} is not recorded yet: run the same survey command again to finish it", i));
  return where;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string faces_csv(const Scene& scene, const std::vector<std::uint32_t>& counts) {
  std::string out = "mesh,name,first_triangle,triangles,never_seen,seen,mean_views,max_views\n";
  auto row = [&](const std::string& mesh, const std::string& name, std::uint64_t first, std::uint64_t n) {
    std::uint64_t never = 0, sum = 0, max = 0;
    for (std::uint64_t t = first; t < first + n; ++t) {
      never += counts[t] == 0;
      sum += counts[t];
      max = std::max<std::uint64_t>(max, counts[t]);
    }
    out += fmt::format("{},{},{},{},{},{},{:.6f},{}\n", mesh, csv_field(name), first, n, never, n - never,
                       n ? static_cast<double>(sum) / static_cast<double>(n) : 0.0, max);
  };
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    row(std::to_string(m), scene.meshes[m].name, scene.meshes[m].first_triangle, scene.meshes[m].triangle_count);
  row("all", "", 0, counts.size());
  return out;
}

// Per cell: the PVS (first sample to see each triangle) and the test points measured against it.
class CellFold {
 public:
  CellFold(const SurveyPlan& plan, std::uint64_t triangles)
      : samples_(plan.samples_per_cell), first_(triangles, kNever), test_stamp_(triangles, 0),
        rows_(samples_), pvs_size_by_first_(samples_, 0), ms_by_point_(samples_, 0.0) {
    for (std::uint32_t k = 1; k <= samples_; ++k) rows_[k - 1].samples = k;
    missed_total_.assign(samples_, 0);
  }

  void add_sample(const ViewRecord& r) {
    sample_views_ += 1;
    ms_by_point_[r.point] += r.ms;
    for (const std::uint32_t id : counted_ids(r))
      if (first_[id] == kNever) {
        first_[id] = r.point;  // records come in point order: the first is the smallest
        touched_.push_back(id);
      }
  }

  void add_test_face(const ViewRecord& r) {
    if (r.point != test_point_) finish_test_point();
    test_point_ = r.point;
    for (const std::uint32_t id : counted_ids(r))
      if (test_stamp_[id] != stamp_) {
        test_stamp_[id] = stamp_;
        test_seen_.push_back(id);
      }
  }

  struct CellResult {
    std::vector<std::uint32_t> pvs;
    std::uint64_t sample_views = 0, test_points = 0;
    double missed_mean = 0.0, missed_max = 0.0;
  };

  CellResult finish_cell() {
    finish_test_point();
    CellResult c;
    c.pvs = touched_;
    std::sort(c.pvs.begin(), c.pvs.end());
    for (const std::uint32_t id : touched_) {
      ++pvs_size_by_first_[first_[id]];
      first_[id] = kNever;
    }
    touched_.clear();
    c.sample_views = sample_views_;
    c.test_points = cell_test_points_;
    c.missed_mean = cell_test_points_ ? cell_missed_sum_ / static_cast<double>(cell_test_points_) : 0.0;
    c.missed_max = cell_missed_max_;
    sample_views_ = cell_test_points_ = 0;
    cell_missed_sum_ = cell_missed_max_ = 0.0;
    test_point_ = kNever;
    ++cells_;
    return c;
  }

  std::vector<AccuracyRow> accuracy() const {
    std::vector<AccuracyRow> rows = rows_;
    std::uint64_t pvs_total = 0;
    double ms = 0.0;
    for (std::uint32_t k = 0; k < samples_; ++k) {
      AccuracyRow& row = rows[k];
      pvs_total += pvs_size_by_first_[k];
      ms += ms_by_point_[k];
      row.mean_pvs_triangles = cells_ ? static_cast<double>(pvs_total) / static_cast<double>(cells_) : 0.0;
      row.sample_view_ms = ms;
      row.pooled_missed = seen_total_ ? static_cast<double>(missed_total_[k]) / static_cast<double>(seen_total_) : 0.0;
      if (row.test_points) row.mean_missed /= static_cast<double>(row.test_points);
    }
    return rows;
  }

 private:
  // A test point's faces are consecutive records: at the next point (or the cell's end), measure it
  // against the PVS of every sample count at once, from the first sample that saw each triangle.
  void finish_test_point() {
    if (test_point_ == kNever) return;
    if (!test_seen_.empty()) {
      std::vector<std::uint64_t> by_first(samples_ + 1, 0);
      for (const std::uint32_t id : test_seen_) ++by_first[first_[id] == kNever ? samples_ : first_[id]];
      const double seen = static_cast<double>(test_seen_.size());
      std::uint64_t missed = by_first[samples_];
      for (std::uint32_t k = samples_; k-- > 0;) {  // with k + 1 samples, ids first seen by sample >= k + 1 are missed
        const double share = static_cast<double>(missed) / seen;
        AccuracyRow& row = rows_[k];
        ++row.test_points;
        row.mean_missed += share;
        row.max_missed = std::max(row.max_missed, share);
        missed_total_[k] += missed;
        if (k + 1 == samples_) {
          ++cell_test_points_;
          cell_missed_sum_ += share;
          cell_missed_max_ = std::max(cell_missed_max_, share);
        }
        missed += by_first[k];
      }
      seen_total_ += test_seen_.size();
    }
    test_seen_.clear();
    ++stamp_;
    test_point_ = kNever;
  }

  std::uint32_t samples_;
  std::vector<std::uint32_t> first_, touched_;
  std::vector<std::uint32_t> test_stamp_, test_seen_;
  std::uint32_t stamp_ = 1, test_point_ = kNever;
  std::vector<AccuracyRow> rows_;
  std::vector<std::uint64_t> missed_total_, pvs_size_by_first_;
  std::vector<double> ms_by_point_;
  std::uint64_t seen_total_ = 0, cells_ = 0;
  std::uint64_t sample_views_ = 0, cell_test_points_ = 0;
  double cell_missed_sum_ = 0.0, cell_missed_max_ = 0.0;
};

// Per triangle, over the counted views of an exact survey: its visible area summed and largest.
std::string face_areas_csv(const SurveySummary& s) {
  std::string out = "triangle,views,area_sum_px2,area_max_px2,area_max_view\n";
  for (std::size_t t = 0; t < s.face_counts.size(); ++t)
    if (s.face_counts[t] > 0)
      out += fmt::format("{},{},{:.9g},{:.9g},{}\n", t, s.face_counts[t], s.area_sum[t], s.area_max[t], s.area_max_view[t]);
  return out;
}

void add_exact_areas(SurveySummary& s, const ViewRecord& r, const std::string& subject) {
  const ExactResult& e = *r.exact;
  if (e.areas_px2.size() != e.ids.size()) throw Error(ErrorKind::FileFormat, subject, "the exact set's areas do not match its ids");
  ExactTotals& t = s.exact;
  ++t.views;
  t.visible_triangles += e.visible_triangles;
  t.visible_px2 += e.visible_px2;
  t.error_bound_px2_max = std::max(t.error_bound_px2_max, e.error_bound_px2);
  t.ms += e.ms;
  for (std::size_t i = 0; i < e.ids.size(); ++i) {
    const std::uint32_t id = e.ids[i];
    s.area_sum[id] += e.areas_px2[i];
    if (e.areas_px2[i] > s.area_max[id]) {
      s.area_max[id] = e.areas_px2[i];
      s.area_max_view[id] = r.index;  // records come in index order: the first of equals
    }
  }
}

void add_totals(SurveySummary& s, const ViewRecord& r, const SurveyPlan& plan, const std::string& subject) {
  s.view_ms += r.ms;
  s.reference_ms += r.reference_ms;
  if (r.failed()) {
    ++s.failed;
    if (s.failures.size() < 10) s.failures.push_back(r.error);
    return;
  }
  if (r.methods.size() != plan.methods.size()) throw Error(ErrorKind::FileFormat, subject, "the record's methods are not the survey's");
  if (r.exact.has_value() != plan.exact)
    throw Error(ErrorKind::FileFormat, subject, plan.exact ? "the record has no exact set" : "the record has an exact set");
  for (std::size_t i = 0; i < r.methods.size(); ++i) {
    const MethodResult& m = r.methods[i];
    MethodTotals& t = s.methods[i];
    if (m.method != plan.methods[i]) throw Error(ErrorKind::FileFormat, subject, "the record's methods are not the survey's");
    ++t.views;
    t.covered_pixels += m.covered_pixels;
    t.visible_triangles += m.visible_triangles;
    t.only_here += m.only_here;
    t.only_first += m.only_first;
    t.ms += m.ms;
    if (m.check) {
      t.checked = true;
      t.check.agree += m.check->agree;
      t.check.edge += m.check->edge;
      t.check.depth_tie += m.check->depth_tie;
      t.check.error += m.check->error;
      t.check.depth_rel_max = std::max(t.check.depth_rel_max, m.check->depth_rel_max);
    }
  }
}

}  // namespace

SurveySummary finalize_survey(const fs::path& dir, const ViewSet& views, const Scene& scene) {
  const SurveyPlan& plan = views.plan();
  const fs::path journal_path = dir / kJournalFile;
  const std::uint64_t triangles = scene.triangles.size();
  if (triangles != plan.triangles) throw InternalError("finalize_survey: the scene is not the plan's");

  SurveySummary s;
  s.views = views.size();
  for (const Method m : plan.methods) {
    MethodTotals t;
    t.method = m;
    s.methods.push_back(t);
  }
  s.face_counts.assign(triangles, 0);
  if (plan.exact) {
    s.area_sum.assign(triangles, 0.0);
    s.area_max.assign(triangles, 0.0f);
    s.area_max_view.assign(triangles, 0);
  }
  const bool cells = plan.source == ViewSource::Cells;
  CellFold fold(plan, cells ? triangles : 0);
  PvsFile pvs;
  std::string pvs_csv = "cell,ix,iy,iz,xmin,ymin,zmin,xmax,ymax,zmax,sample_views,pvs_triangles,test_points,missed_mean,missed_max\n";
  if (cells) {
    pvs = {plan.cells, plan.samples_per_cell, plan.region, triangles, plan.seed, plan.scene_hash, {}};
    s.cells = cell_count(plan);
  }
  auto finish_cell = [&](std::uint64_t cell) {
    CellFold::CellResult c = fold.finish_cell();
    const auto xyz = views.cell_coordinates(cell);
    const Bounds box = views.cell_box(cell);
    pvs_csv += fmt::format("{},{},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{},{},{:.6f},{:.6f}\n", cell, xyz[0],
                           xyz[1], xyz[2], box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z, c.sample_views,
                           c.pvs.size(), c.test_points, c.missed_mean, c.missed_max);
    s.max_pvs_triangles = std::max<std::uint64_t>(s.max_pvs_triangles, c.pvs.size());
    s.mean_pvs_triangles += static_cast<double>(c.pvs.size()) / static_cast<double>(s.cells);
    pvs.sets.push_back(std::move(c.pvs));
  };

  // Read every record in index order, writing the sorted journal beside the old one as we go.
  fs::path sorted_path = journal_path;
  std::string sorted_name = ".";  // GCC 12 warns (-Wrestrict, falsely) on "." + string
  sorted_name += journal_path.filename().string();
  sorted_name += ".sorted";
  sorted_path.replace_filename(sorted_name);
  {
    const MappedFile file(journal_path);
    const std::string_view text = file.text();
    const std::vector<LineSpan> where = locate_records(text, views.size(), journal_path.string());
    std::ofstream sorted(sorted_path, std::ios::binary);
    const std::uint64_t points = plan.samples_per_cell + plan.test_points;
    for (std::uint64_t i = 0; i < views.size(); ++i) {
      const std::string_view line = text.substr(where[i].offset, where[i].length);
      sorted.write(line.data(), static_cast<std::streamsize>(line.size()));
      s.journal_bytes += line.size();
      s.max_record_bytes = std::max<std::uint64_t>(s.max_record_bytes, line.size());
      const std::string subject = fmt::format("{}:{}", journal_path.string(), where[i].line);
      const ViewRecord r = record_from_line(line.substr(0, line.size() - 1), subject, true);
      if (r.index != i) throw Error(ErrorKind::FileFormat, subject, "the record's index moved");
      add_totals(s, r, plan, subject);
      if (!r.failed()) {
        for (const std::uint32_t id : counted_ids(r)) {
          if (id >= triangles)
            throw Error(ErrorKind::FileFormat, subject, fmt::format("triangle id {} is beyond the scene's {}", id, triangles));
          if (r.kind != ViewKind::Test) ++s.face_counts[id];
        }
        if (r.exact && r.kind != ViewKind::Test) add_exact_areas(s, r, subject);
        if (r.kind == ViewKind::Test) {
          s.test_views += 1;
          fold.add_test_face(r);
        } else {
          ++s.counted_views;
          if (r.kind == ViewKind::Sample) fold.add_sample(r);
        }
      }
      if (cells && (i + 1) % (points * kCubeFaces) == 0) finish_cell(i / (points * kCubeFaces));
    }
    sorted.close();
    if (!sorted) throw Error(ErrorKind::FileIo, sorted_path.string(), "cannot write the sorted journal");
  }
  for (const std::uint32_t c : s.face_counts) s.faces_seen += c > 0;

  // The outputs, each written whole and renamed into place; the sorted journal last (both orders
  // are valid journals, so an interruption anywhere here is resumed by finalizing again).
  write_file_atomically(dir / kFacesFile,
                        faces_to_bytes({plan.exact ? std::string("exact") : std::string(method_name(plan.methods.front())),
                                        s.counted_views, plan.scene_hash, s.face_counts}));
  write_file_atomically(dir / kFacesCsvFile, faces_csv(scene, s.face_counts));
  if (plan.exact) write_file_atomically(dir / kFaceAreasCsvFile, face_areas_csv(s));
  if (cells) {
    const std::vector<std::uint8_t> bytes = pvs_to_bytes(pvs);
    s.pvs_bytes = bytes.size();
    write_file_atomically(dir / kPvsFile, bytes);
    write_file_atomically(dir / kPvsCsvFile, pvs_csv);
    if (plan.test_points > 0) s.accuracy = fold.accuracy();
  }
  std::error_code error;
  fs::rename(sorted_path, journal_path, error);
  if (error) throw Error(ErrorKind::FileIo, journal_path.string(), "cannot move the sorted journal into place: " + error.message());
  return s;
}

}  // namespace sightline::survey
