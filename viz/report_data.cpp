#include "viz/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "jobs/result_row_grasp.hpp"
#include "stats/analysis_spec.hpp"
#include "viz/result_row_scene.hpp"

namespace gwsweep::viz {
namespace {

std::optional<std::size_t> find_column(const TableSchema& schema, std::string_view name) {
  for (std::size_t c = 0; c < schema.size(); ++c)
    if (schema[c].name == name) return c;
  return std::nullopt;
}

std::string metadata_text(const std::vector<KeyValue>& metadata, std::string_view key) {
  for (const KeyValue& kv : metadata)
    if (kv.key == key) return kv.value;
  return "";
}

void progress(const ReportOptions& options, std::string_view line) {
  if (options.progress) options.progress(line);
}

// "--model pcwf --edges 8 --ref 0,0,-60 --torque-scale 100 --space slice --slice-at ..." ->
// "slice": the wrench space is recorded only inside the eval arguments.
std::string space_of(const std::string& eval_arguments) {
  const std::string flag = "--space ";
  const std::size_t at = eval_arguments.find(flag);
  if (at == std::string::npos) return "";
  const std::size_t start = at + flag.size();
  return eval_arguments.substr(start, eval_arguments.find(' ', start) - start);
}

std::vector<ReportSetting> settings_of(const ReportInput& input) {
  const std::vector<KeyValue>& md = *input.metadata;
  std::vector<ReportSetting> out;
  auto add = [&](std::string key, std::string label, std::string value) {
    if (!value.empty()) out.push_back({std::move(key), std::move(label), std::move(value)});
  };
  add("source", "result file", input.label);
  add("rows", "rows", std::to_string(input.rows->num_rows()));
  add("gwsweep.study_file", "study file", metadata_text(md, "gwsweep.study_file"));
  add("gwsweep.study_sha256", "study SHA-256", metadata_text(md, "gwsweep.study_sha256"));
  add("gwsweep.seed", "seed", metadata_text(md, "gwsweep.seed"));
  add("gwsweep.total_samples", "samples", metadata_text(md, "gwsweep.total_samples"));
  add("gwsweep.object_file", "object", metadata_text(md, "gwsweep.object_file"));
  add("gwsweep.mesh_file", "mesh", metadata_text(md, "gwsweep.mesh_file"));
  add("gwsweep.contact_model", "contact model", metadata_text(md, "gwsweep.contact_model"));
  const std::string eval_arguments = metadata_text(md, "gwsweep.eval_arguments");
  add("space", "wrench space", space_of(eval_arguments));
  add("gwsweep.eval_arguments", "eval arguments", eval_arguments);
  add("gwsweep.torque_reference_mm", "torque reference (mm)",
      metadata_text(md, "gwsweep.torque_reference_mm"));
  add("gwsweep.torque_scale_mm", "torque scale (mm)", metadata_text(md, "gwsweep.torque_scale_mm"));
  const std::string prefix = "gwsweep.disturbance.";
  for (const KeyValue& kv : md)
    if (kv.key.starts_with(prefix))
      add(kv.key, "disturbance " + kv.key.substr(prefix.size()) + " (N, N*mm)", kv.value);
  add("gwsweep.version", "gwsweep version", metadata_text(md, "gwsweep.version"));
  add("gwsweep.source_commit", "source commit", metadata_text(md, "gwsweep.source_commit"));
  return out;
}

// The swept axes: the float64 grid_* columns, in file order.
std::vector<std::string> axes_of(const TableSchema& schema) {
  std::vector<std::string> axes;
  for (const ColumnSpec& c : schema)
    if (c.name.starts_with("grid_") && c.type == PhysicalType::float64) axes.push_back(c.name);
  return axes;
}

// The Q_eps column: q_eps, or q_eps_linf in a study of the L-infinity norm ([metrics] norm).
std::string q_eps_column_of(const TableSchema& schema) {
  return find_column(schema, "q_eps") ? "q_eps" : "q_eps_linf";
}

// q_eps (or q_eps_linf), then every q_w_* column (q_eps_signed is left out: it is q_eps where force closure
// holds, and its negative side is not a quality).
std::vector<std::string> metrics_of(const TableSchema& schema) {
  std::vector<std::string> metrics;
  for (const ColumnSpec& c : schema) {
    if (c.type != PhysicalType::float64) continue;
    if (c.name == "q_eps" || c.name == "q_eps_linf" || is_q_w_metric(c.name))
      metrics.push_back(c.name);
  }
  return metrics;
}

// The table summarized for the fractions: the axes, then 0/1 columns whose means are the
// force-closure and resisted fractions (so their intervals are summarize's bootstrap of a mean).
struct IndicatorTable {
  TableSchema schema;
  RowBatch rows;
  std::vector<std::string> metrics;
};

IndicatorTable indicator_table(const TableSchema& schema, const RowBatch& rows,
                               const std::vector<std::string>& axes,
                               const std::vector<std::string>& metrics) {
  IndicatorTable out;
  for (const std::string& axis : axes) {
    const std::size_t c = *find_column(schema, axis);
    out.schema.push_back(schema[c]);
    out.rows.columns.push_back(rows.columns[c]);
  }
  auto add = [&](std::string name, std::string description, std::vector<double> values) {
    out.schema.push_back(double_column(name, "", std::move(description)));
    out.rows.columns.emplace_back(std::move(values));
    out.metrics.push_back(std::move(name));
  };
  if (const auto fc = find_column(schema, "force_closure");
      fc && schema[*fc].type == PhysicalType::boolean) {
    const auto& closed = rows.values<bool>(*fc);
    add("force_closure", "1 where the grasp is in force closure",
        std::vector<double>(closed.begin(), closed.end()));
  }
  for (const std::string& metric : metrics) {
    if (!is_q_w_metric(metric)) continue;
    const auto& q = rows.values<double>(*find_column(schema, metric));
    std::vector<double> resisted(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) resisted[i] = std::isfinite(q[i]) ? 1.0 : 0.0;
    add("resisted_" + metric.substr(4), "1 where " + metric + " is finite", std::move(resisted));
  }
  return out;
}

// Row -> index of its grid point among the sorted distinct tuples of axis values (summarize's
// group order: numbers numerically), so histogram groups line up with the summaries' groups.
std::vector<std::size_t> group_of_rows(const TableSchema& schema, const RowBatch& rows,
                                       const std::vector<std::string>& axes, std::size_t* groups) {
  const std::size_t n = rows.num_rows();
  std::vector<const std::vector<double>*> columns;
  for (const std::string& axis : axes)
    columns.push_back(&rows.values<double>(*find_column(schema, axis)));
  std::map<std::vector<double>, std::size_t> index;
  std::vector<std::vector<double>> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto* column : columns) keys[i].push_back((*column)[i]);
    index.emplace(keys[i], 0);
  }
  std::size_t next = 0;
  for (auto& [key, value] : index) value = next++;
  std::vector<std::size_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = index.at(keys[i]);
  *groups = n == 0 ? 0 : index.size();
  return out;
}

// Edges of `bins` equal bins over [lo, hi]; one bin of width 1 around a single value (a
// constant metric still shows as one bar at its value).
std::vector<double> bin_edges(double lo, double hi, std::size_t bins) {
  if (!(hi > lo)) return {lo - 0.5, lo + 0.5};
  std::vector<double> edges(bins + 1);
  for (std::size_t k = 0; k <= bins; ++k)
    edges[k] = lo + (hi - lo) * (static_cast<double>(k) / static_cast<double>(bins));
  edges[bins] = hi;  // exactly the largest value, whatever the rounding of the steps
  return edges;
}

std::size_t bin_of(double x, const std::vector<double>& edges) {
  const std::size_t bins = edges.size() - 1;
  // The last edge closes the last bin; upper_bound - 1 is the bin whose left edge is <= x.
  const auto it = std::upper_bound(edges.begin(), edges.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - edges.begin());
  return std::min(k == 0 ? 0 : k - 1, bins - 1);
}

ReportHistogram histogram_of(const std::string& metric, const std::vector<double>& q,
                             const std::vector<std::size_t>& group, std::size_t groups,
                             std::size_t bins) {
  ReportHistogram h;
  h.metric = metric;
  const bool q_w = is_q_w_metric(metric);
  h.scale = q_w ? "resistance" : metric;
  h.unit = q_w ? "1/N" : "N";
  h.total = q.size();
  h.infinite_by_group.assign(groups, 0);
  // What is binned: q_eps as it is; Q_w as its resistance 1 / Q_w (heavy tailed: a few grasps
  // that barely resist need huge forces), over finite, positive Q_w only.
  std::vector<double> value(q.size());
  std::vector<char> binned(q.size(), 0);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) {
      ++h.infinite;
      ++h.infinite_by_group[group[i]];
      continue;
    }
    if (q_w && q[i] <= 0.0) {
      ++h.zero;
      continue;
    }
    value[i] = q_w ? 1.0 / q[i] : q[i];
    binned[i] = 1;
    lo = std::min(lo, value[i]);
    hi = std::max(hi, value[i]);
  }
  if (lo > hi) return h;  // nothing finite to bin
  h.edges = bin_edges(lo, hi, bins);
  h.counts.assign(h.edges.size() - 1, 0);
  h.counts_by_group.assign(groups, std::vector<std::size_t>(h.counts.size(), 0));
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!binned[i]) continue;
    const std::size_t k = bin_of(value[i], h.edges);
    ++h.counts[k];
    ++h.counts_by_group[group[i]][k];
  }
  return h;
}

// The samples for GWS pictures: the nominal one (the first sample of the first grid point:
// at grid point 0 of a sweep whose noise axes start at 0 it is the unperturbed grasp), and the
// best and the worst by q_eps (ties: by q_eps_signed where the file has it, then the lowest
// sample id, so the choice is deterministic). The best and the worst are chosen among the rows
// that can be drawn (status "ok"): a row whose markers did not project has q_eps = 0 and would
// otherwise be "the worst" with no picture to show; only when no row is "ok" (or the file has no
// status column, and so no pictures at all) are they chosen among every row.
std::vector<ReportSample> chosen_samples(const TableSchema& schema, const RowBatch& rows) {
  const auto sample_c = find_column(schema, "sample");
  const auto q_eps_c = find_column(schema, q_eps_column_of(schema));
  const std::size_t n = rows.num_rows();
  if (!sample_c || schema[*sample_c].type != PhysicalType::int64 || n == 0) return {};
  const auto& sample = rows.values<std::int64_t>(*sample_c);
  const auto& q_eps = rows.values<double>(*q_eps_c);
  const std::vector<double>* signed_q = nullptr;
  if (const auto c = find_column(schema, "q_eps_signed");
      c && schema[*c].type == PhysicalType::float64)
    signed_q = &rows.values<double>(*c);
  std::vector<std::int64_t> grid(n, 0);
  if (const auto c = find_column(schema, "grid_point");
      c && schema[*c].type == PhysicalType::int32) {
    const auto& g = rows.values<std::int32_t>(*c);
    grid.assign(g.begin(), g.end());
  }
  // Which rows the best and the worst are chosen among: those that can be drawn.
  std::vector<char> drawable(n, 1);
  std::size_t left_out = 0;
  if (const auto c = find_column(schema, "status");
      c && schema[*c].type == PhysicalType::byte_array) {
    const auto& status = rows.values<std::string>(*c);
    for (std::size_t i = 0; i < n; ++i) drawable[i] = status[i] == "ok";
    left_out = static_cast<std::size_t>(std::count(drawable.begin(), drawable.end(), 0));
    if (left_out == n) {  // nothing can be drawn: choose among every row, as without a status
      drawable.assign(n, 1);
      left_out = 0;
    }
  }
  // a before b in the order "better": higher q_eps, then higher q_eps_signed, then lower id.
  auto better = [&](std::size_t a, std::size_t b) {
    if (q_eps[a] != q_eps[b]) return q_eps[a] > q_eps[b];
    if (signed_q && (*signed_q)[a] != (*signed_q)[b]) return (*signed_q)[a] > (*signed_q)[b];
    return sample[a] < sample[b];
  };
  const std::size_t first = static_cast<std::size_t>(
      std::find(drawable.begin(), drawable.end(), 1) - drawable.begin());
  std::size_t nominal = 0, best = first, worst = first;
  for (std::size_t i = 1; i < n; ++i) {
    if (std::pair(grid[i], sample[i]) < std::pair(grid[nominal], sample[nominal])) nominal = i;
    if (!drawable[i] || i == first) continue;
    if (better(i, best)) best = i;
    // worst: the last in the "better" order, ties broken towards the lowest id as well
    const bool worse = q_eps[i] != q_eps[worst] ? q_eps[i] < q_eps[worst]
                       : signed_q && (*signed_q)[i] != (*signed_q)[worst]
                           ? (*signed_q)[i] < (*signed_q)[worst]
                           : sample[i] < sample[worst];
    if (worse) worst = i;
  }
  auto make = [&](std::string role, std::size_t i, std::string why) {
    ReportSample s;
    s.role = std::move(role);
    s.sample = sample[i];
    s.grid_point = grid[i];
    s.q_eps = q_eps[i];
    s.why = std::move(why);
    s.row = i;
    return s;
  };
  std::string among;
  if (left_out > 0)
    among = " among the rows that can be drawn (" + std::to_string(left_out) +
            (left_out == 1 ? " row" : " rows") + " whose markers did not project left out)";
  const std::string ties = signed_q ? " (ties: by q_eps_signed, then the lowest sample id)"
                                    : " (ties: the lowest sample id)";
  return {make("nominal", nominal, "the first sample of the first grid point"),
          make("best", best, "the highest q_eps" + among + ties),
          make("worst", worst, "the lowest q_eps" + among + ties)};
}

// The chosen samples' GWS pictures, each rebuilt from the file alone and drawn with one shared
// scale (the page's). A sample that cannot be drawn says why instead; the rest of the report
// does not depend on the pictures, so nothing here stops it.
void draw_samples(const ReportInput& input, std::vector<ReportSample>& samples) {
  std::optional<ResultRowGrasps> grasps;
  std::string unavailable;
  try {
    grasps.emplace(input.label, *input.schema, *input.rows, *input.metadata);
  } catch (const std::runtime_error& e) {
    unavailable = e.what();
  }
  for (ReportSample& s : samples) {
    if (!grasps) {
      s.not_drawn = unavailable;
      continue;
    }
    try {
      const ResultRowGrasp row = grasps->rebuild(s.row);
      s.scene = result_row_scene(row, s.role + ": " + result_row_name(row),
                                 default_drawn_space(grasps->options()));
    } catch (const std::exception& e) {
      s.not_drawn = e.what();
    }
  }
}

std::optional<double> resisted_fraction_of(const GroupSummary& group, const std::string& metric) {
  for (const MetricSummary& m : group.metrics)
    if (m.metric == metric) return m.resisted_fraction;
  return std::nullopt;
}

}  // namespace

ReportData build_report_data(const ReportInput& input, const ReportOptions& options) {
  const TableSchema& schema = *input.schema;
  const RowBatch& rows = *input.rows;
  const auto q_eps_c = find_column(schema, q_eps_column_of(schema));
  if (!q_eps_c || schema[*q_eps_c].type != PhysicalType::float64)
    throw std::invalid_argument(
        input.label + ": no q_eps (or q_eps_linf) column of doubles: not the results of a study");

  ReportData data;
  data.source = input.label;
  data.rows = rows.num_rows();
  data.settings = settings_of(input);
  data.study_toml = metadata_text(*input.metadata, "gwsweep.study_toml");
  data.axes = axes_of(schema);
  data.metrics = metrics_of(schema);
  data.bootstrap = options.bootstrap;

  SummaryRequest request;
  request.by = data.axes;
  request.metrics = data.metrics;
  request.bootstrap = options.bootstrap;

  progress(options, "statistics per grid point");
  data.by_grid_point = summarize_table(schema, rows, request);
  progress(options, "fractions per grid point");
  {
    const IndicatorTable indicators = indicator_table(schema, rows, data.axes, data.metrics);
    SummaryRequest fractions = request;
    fractions.metrics = indicators.metrics;
    if (!fractions.metrics.empty()) {
      data.fractions = summarize_table(indicators.schema, indicators.rows, fractions);
      // The estimate shown is summarize's fraction (ones / rows), which the mean of the 0/1
      // values, summed as deviations from the first, can miss in the last bit.
      for (std::size_t g = 0; g < data.fractions.groups.size(); ++g) {
        for (MetricSummary& m : data.fractions.groups[g].metrics) {
          const GroupSummary& stats = data.by_grid_point.groups.at(g);
          const std::optional<double> exact =
              m.metric == "force_closure"
                  ? stats.force_closure_fraction
                  : resisted_fraction_of(stats, "q_w_" + m.metric.substr(9));
          if (exact) m.description.mean = *exact;
        }
      }
    }
  }
  for (const std::string& axis : data.axes) {
    progress(options, "sensitivity to " + axis);
    SummaryRequest by_axis = request;
    by_axis.by = {axis};
    data.by_axis.push_back(summarize_table(schema, rows, by_axis));
  }

  progress(options, "distributions");
  std::size_t groups = 0;
  const std::vector<std::size_t> group = group_of_rows(schema, rows, data.axes, &groups);
  for (const std::string& metric : data.metrics)
    data.histograms.push_back(
        histogram_of(metric, rows.values<double>(*find_column(schema, metric)), group, groups,
                     std::max<std::size_t>(1, options.histogram_bins)));

  if (!data.study_toml.empty()) {
    const std::string study = metadata_text(*input.metadata, "gwsweep.study_file");
    const AnalysisSpec spec =
        parse_analysis_spec(data.study_toml, study.empty() ? input.label : study);
    if (!spec.empty()) {
      progress(options, "analyses (the study's [analysis])");
      data.analyses = run_analyses(spec, schema, rows, options.bootstrap.threads);
    }
  }
  progress(options, "GWS pictures of the chosen samples");
  data.samples = chosen_samples(schema, rows);
  draw_samples(input, data.samples);
  return data;
}

}  // namespace gwsweep::viz
