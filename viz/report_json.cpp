// report_data_json: the report's model as JSON for the page (docs/report.md#data).
#include <string>
#include <type_traits>

#include "stats/summary_table.hpp"
#include "viz/gws_page.hpp"
#include "viz/json_writer.hpp"
#include "viz/report_data.hpp"

namespace gwsweep::viz {
namespace {

// The report's vocabulary over viz::JsonWriter (its numbers round-trip, +-inf become "inf" /
// "-inf", and no "</script>" can appear), with typed names so each call says what it writes.
class Json {
 public:
  Json& begin_object() { return done(w_.begin_object()); }
  Json& end_object() { return done(w_.end_object()); }
  Json& begin_array() { return done(w_.begin_array()); }
  Json& end_array() { return done(w_.end_array()); }
  Json& key(std::string_view name) { return done(w_.key(name)); }
  Json& string(std::string_view value) { return done(w_.value(value)); }
  Json& number(double value) { return done(w_.value(value)); }
  template <typename Integer>
  requires std::is_integral_v<Integer> Json& integer(Integer value) {
    return done(w_.value(static_cast<long long>(value)));
  }
  Json& boolean(bool value) { return done(w_.value(value)); }
  Json& null() { return done(w_.null()); }
  Json& raw(std::string_view json) { return done(w_.raw(json)); }
  /// An undefined statistic is null.
  Json& optional(const std::optional<double>& value) { return value ? number(*value) : null(); }
  std::string take() const { return w_.text(); }

 private:
  Json& done(JsonWriter&) { return *this; }
  JsonWriter w_;
};

// A cell of a group key: numbers as numbers, text as strings.
void cell(Json& j, const RowBatch& batch, std::size_t column, std::size_t row) {
  std::visit(
      [&](const auto& values) {
        using T = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<T, bool>)
          j.boolean(values[row]);
        else if constexpr (std::is_same_v<T, double>)
          j.number(values[row]);
        else if constexpr (std::is_same_v<T, std::string>)
          j.string(values[row]);
        else
          j.integer(values[row]);
      },
      batch.columns.at(column));
}

void interval(Json& j, const std::optional<BootstrapInterval>& ci) {
  if (!ci) {
    j.null();
    return;
  }
  j.begin_object();
  j.key("estimate").number(ci->estimate);
  j.key("percentile")
      .begin_array()
      .number(ci->percentile.lower)
      .number(ci->percentile.upper)
      .end_array();
  j.key("bca").begin_array().number(ci->bca.lower).number(ci->bca.upper).end_array();
  j.key("bca_status").string(bca_status_name(ci->bca_status));
  j.end_object();
}

void summary(Json& j, const Summary& s) {
  j.begin_object();
  j.key("key_columns").begin_array();
  for (const ColumnSpec& c : s.key_columns) j.string(c.name);
  j.end_array();
  j.key("groups").begin_array();
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    const GroupSummary& group = s.groups[g];
    j.begin_object();
    j.key("key").begin_object();
    for (std::size_t c = 0; c < s.key_columns.size(); ++c) {
      j.key(s.key_columns[c].name);
      cell(j, s.keys, c, g);
    }
    j.end_object();
    j.key("count").integer(group.count);
    j.key("force_closure_fraction").optional(group.force_closure_fraction);
    j.key("metrics").begin_array();
    for (const MetricSummary& m : group.metrics) {
      j.begin_object();
      j.key("metric").string(m.metric);
      j.key("count").integer(m.description.count);
      j.key("finite").integer(m.description.finite);
      j.key("mean").optional(m.description.mean);
      j.key("sd").optional(m.description.sd);
      j.key("median").optional(m.description.median);
      j.key("mean_ci");
      interval(j, m.mean_ci);
      j.key("median_ci");
      interval(j, m.median_ci);
      j.key("resisted_fraction").optional(m.resisted_fraction);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void histogram(Json& j, const ReportHistogram& h) {
  auto counts = [&](const std::vector<std::size_t>& values) {
    j.begin_array();
    for (std::size_t v : values) j.integer(v);
    j.end_array();
  };
  j.begin_object();
  j.key("metric").string(h.metric);
  j.key("scale").string(h.scale);
  j.key("unit").string(h.unit);
  j.key("edges").begin_array();
  for (double e : h.edges) j.number(e);
  j.end_array();
  j.key("counts");
  counts(h.counts);
  j.key("counts_by_group").begin_array();
  for (const auto& group : h.counts_by_group) counts(group);
  j.end_array();
  j.key("total").integer(h.total);
  j.key("infinite").integer(h.infinite);
  j.key("zero").integer(h.zero);
  j.key("infinite_by_group");
  counts(h.infinite_by_group);
  j.end_object();
}

void strings(Json& j, const std::vector<std::string>& items) {
  j.begin_array();
  for (const std::string& s : items) j.string(s);
  j.end_array();
}

void analyses(Json& j, const AnalysisReport& r, const std::string& source) {
  j.begin_object();
  j.key("resamples").integer(r.spec.resamples);
  j.key("permutations").integer(r.spec.permutations);
  j.key("level").number(r.spec.level);
  j.key("seed").integer(r.spec.seed);
  j.key("names");
  strings(j, r.names);
  j.key("kinds").begin_array();
  for (std::size_t k = 0; k < r.names.size(); ++k)
    j.string(k < r.spec.spreads.size() ? "spread" : "compare");
  j.end_array();
  j.key("compares").begin_array();
  for (const CompareAnalysis& c : r.spec.compares) {
    j.begin_object();
    j.key("name").string(c.name);
    j.key("metric").string(c.metric);
    j.key("statistic").string(trial_statistic_name(c.statistic));
    j.key("by");
    strings(j, c.by);
    j.key("where").string(c.where.describe());
    j.key("a").string(c.a_label);
    j.key("b").string(c.b_label);
    j.end_object();
  }
  j.end_array();
  j.key("grid_columns");
  strings(j, r.grid_columns);
  j.key("grid_points").begin_array();
  for (const AnalysisGridPoint& p : r.grid_points) {
    j.begin_object().key("grid_point").integer(p.grid_point).key("values").begin_array();
    for (double v : p.values) j.number(v);
    j.end_array().end_object();
  }
  j.end_array();
  j.key("fingers");
  strings(j, r.fingers);
  j.key("rows").begin_array();
  for (const AnalysisRow& row : r.rows) {
    j.begin_object();
    j.key("analysis").integer(row.analysis);
    j.key("kind").string(row.is_compare ? "compare" : "spread");
    j.key("grid_index").integer(row.grid_index);
    j.key("group");
    strings(j, row.group);
    j.key("trials").integer(row.trials);
    j.key("observations").integer(row.observations);
    if (row.is_compare) {
      const CompareResult& c = row.compare;
      j.key("trials_a").integer(c.trials_a);
      j.key("trials_b").integer(c.trials_b);
      j.key("infinite_a").integer(c.infinite_a);
      j.key("infinite_b").integer(c.infinite_b);
      j.key("estimate_a").optional(c.estimate_a);
      j.key("estimate_b").optional(c.estimate_b);
      j.key("difference").optional(c.difference);
      j.key("defined").boolean(c.defined);
      if (c.defined) {
        j.key("ci").begin_array().number(c.ci_low).number(c.ci_high).end_array();
        j.key("p_value").number(c.p_value);
      } else {
        j.key("ci").null();
        j.key("p_value").null();
      }
      j.key("permutation_exact").boolean(c.permutation_exact);
      j.key("reason").string(c.reason);
      // analyze's marks: '+' the interval of B - A is above 0, '-' below, '.' it holds 0.
      j.key("verdict").string(!c.defined        ? "undefined"
                              : c.ci_low > 0.0  ? "+"
                              : c.ci_high < 0.0 ? "-"
                                                : ".");
    } else {
      j.key("rms_3d").number(row.spread.rms_3d);
      j.key("rms_axis").begin_array();
      for (double v : row.spread.rms_axis) j.number(v);
      j.end_array();
      j.key("per_finger_rms_3d").begin_array();
      for (double v : row.spread.per_finger_rms_3d) j.number(v);
      j.end_array();
    }
    j.end_object();
  }
  j.end_array();
  // analyze --verdicts, verbatim: the page shows the same text the terminal does.
  j.key("verdicts_text").string(format_analysis_text(r, source, true));
  j.end_object();
}

}  // namespace

std::string report_data_json(const ReportData& data) {
  Json j;
  j.begin_object();
  j.key("format").string("gwsweep.report/1");
  j.key("source").string(data.source);
  j.key("rows").integer(data.rows);
  j.key("settings").begin_array();
  for (const ReportSetting& s : data.settings)
    j.begin_object()
        .key("key")
        .string(s.key)
        .key("label")
        .string(s.label)
        .key("value")
        .string(s.value)
        .end_object();
  j.end_array();
  j.key("study_toml").string(data.study_toml);
  j.key("axes");
  strings(j, data.axes);
  j.key("metrics");
  strings(j, data.metrics);
  j.key("bootstrap").begin_object();
  j.key("resamples").integer(data.bootstrap.resamples);
  j.key("level").number(data.bootstrap.level);
  j.key("seed").integer(data.bootstrap.seed);
  j.end_object();
  j.key("fractions");
  summary(j, data.fractions);
  j.key("by_grid_point");
  summary(j, data.by_grid_point);
  j.key("by_axis").begin_array();
  for (std::size_t a = 0; a < data.by_axis.size(); ++a) {
    j.begin_object().key("axis").string(data.axes[a]).key("summary");
    summary(j, data.by_axis[a]);
    j.end_object();
  }
  j.end_array();
  j.key("histograms").begin_array();
  for (const ReportHistogram& h : data.histograms) histogram(j, h);
  j.end_array();
  j.key("analyses");
  if (data.analyses)
    analyses(j, *data.analyses, data.source);
  else
    j.null();
  j.key("samples").begin_array();
  std::vector<GwsScene> scenes;
  for (const ReportSample& s : data.samples) {
    j.begin_object();
    j.key("role").string(s.role);
    j.key("sample").integer(s.sample);
    j.key("grid_point").integer(s.grid_point);
    j.key("q_eps").number(s.q_eps);
    j.key("why").string(s.why);
    // The index of its picture in gws.grasps, or null with the reason.
    j.key("picture");
    if (s.scene) {
      j.integer(scenes.size());
      scenes.push_back(*s.scene);
    } else {
      j.null();
    }
    j.key("not_drawn").string(s.not_drawn);
    j.end_object();
  }
  j.end_array();
  // The pictures as gwsweep plot gws's page data (one shared scale: gws.extent).
  j.key("gws").raw(gws_scene_json(scenes, GwsPageOptions{}));
  j.end_object();
  return j.take();
}

}  // namespace gwsweep::viz
