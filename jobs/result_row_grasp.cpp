#include "jobs/result_row_grasp.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "jobs/recorded_eval_arguments.hpp"

namespace gwsweep {
namespace {

constexpr const char* kEvalArgumentsKey = "gwsweep.eval_arguments";
constexpr const char* kWrenchAxes[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
// Files written before gwsweep recorded its provenance lack the columns and keys below.
constexpr const char* kOlderFile =
    " (a file written by an older gwsweep, before result rows recorded their provenance: run the "
    "study again to draw its rows)";

std::optional<std::size_t> find_column(const TableSchema& schema, std::string_view name) {
  for (std::size_t c = 0; c < schema.size(); ++c)
    if (schema[c].name == name) return c;
  return std::nullopt;
}

const char* type_text(PhysicalType type) {
  switch (type) {
    case PhysicalType::boolean:
      return "booleans";
    case PhysicalType::int32:
      return "32-bit integers";
    case PhysicalType::int64:
      return "64-bit integers";
    case PhysicalType::float64:
      return "doubles";
    case PhysicalType::byte_array:
      return "strings";
  }
  return "?";
}

const std::string* metadata_value(const std::vector<KeyValue>& metadata, std::string_view key) {
  for (const KeyValue& kv : metadata)
    if (kv.key == key) return &kv.value;
  return nullptr;
}

// A wrench as wrench_text writes it: "fx,fy,fz,tx,ty,tz" in shortest round-trip form.
std::optional<Disturbance> parse_wrench(const std::string& name, std::string_view text) {
  Disturbance d;
  d.name = name;
  double v[6];
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (int k = 0; k < 6; ++k) {
    const auto [next, error] = std::from_chars(at, end, v[k]);
    if (error != std::errc() || !std::isfinite(v[k])) return std::nullopt;
    at = next;
    if (k < 5) {
      if (at == end || *at != ',') return std::nullopt;
      ++at;
    }
  }
  if (at != end) return std::nullopt;
  d.force = Vec3(v[0], v[1], v[2]);
  d.torque = Vec3(v[3], v[4], v[5]);
  return d;
}

}  // namespace

ResultRowGrasps::ResultRowGrasps(std::string source, const TableSchema& schema,
                                 const RowBatch& rows, const std::vector<KeyValue>& metadata)
    : source_(std::move(source)), schema_(schema), rows_(rows) {
  const auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error(source_ + ": " + what);
  };
  const auto column = [&](const std::string& name, PhysicalType type, const std::string& purpose) {
    const std::optional<std::size_t> c = find_column(schema_, name);
    if (!c) fail("no column '" + name + "' (" + purpose + ")" + kOlderFile);
    if (schema_[*c].type != type)
      fail("column '" + name + "' holds " + type_text(schema_[*c].type) + ", not " +
           type_text(type));
    return *c;
  };

  const std::string* arguments = metadata_value(metadata, kEvalArgumentsKey);
  if (!arguments)
    fail(std::string("no ") + kEvalArgumentsKey + " in its metadata (the evaluation settings)" +
         kOlderFile);
  try {
    options_ = parse_recorded_eval_arguments(*arguments);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }

  sample_ = column("sample", PhysicalType::int64, "the sample id");
  grid_point_ = column("grid_point", PhysicalType::int32, "the grid point");
  status_ = column("status", PhysicalType::byte_array, "whether the row has a grasp");
  force_closure_ = column("force_closure", PhysicalType::boolean, "a stored metric");
  // The stored metrics' columns are those of the study's norm (study_schema.hpp).
  const bool linf = options_.norm == GwsNorm::linf;
  q_eps_ = column(linf ? "q_eps_linf" : "q_eps", PhysicalType::float64, "a stored metric");
  if (!linf) {
    q_eps_signed_ = column("q_eps_signed", PhysicalType::float64, "a stored metric");
    n_facets_ = column("n_facets", PhysicalType::int32, "a stored metric");
  }
  if (find_column(schema_, "trial")) {
    trial_ = column("trial", PhysicalType::byte_array, "the trial id");
    replicate_ = column("replicate", PhysicalType::int32, "the trial's replicate");
  }

  // Fingers: one mu_<F> column each, in the file's finger order (study_schema.hpp).
  for (const ColumnSpec& spec : schema_)
    if (spec.name.starts_with("mu_")) fingers_.push_back(spec.name.substr(3));
  if (fingers_.empty())
    fail(std::string("no mu_<finger> column (each finger's friction)") + kOlderFile);
  for (const std::string& f : fingers_) {
    std::array<std::size_t, 7> c{};
    const char* parts[6] = {"_x", "_y", "_z", "_nx", "_ny", "_nz"};
    for (int k = 0; k < 6; ++k)
      c[k] = column(f + parts[k], PhysicalType::float64,
                    k < 3 ? "the contact point of " + f : "the inward normal at " + f);
    c[6] = column("mu_" + f, PhysicalType::float64, "the friction of " + f);
    finger_columns_.push_back(c);
  }

  // Disturbances: one q_w_<D> column each. q_w_applied repeats the Q_w of the disturbance a
  // trial was lifted against (a factor of the trial), so it is not one of its own.
  for (std::size_t c = 0; c < schema_.size(); ++c) {
    const std::string& name = schema_[c].name;
    const std::string prefix = linf ? "q_w_linf_" : "q_w_";
    if (!name.starts_with(prefix) || name == prefix + "applied") continue;
    // A disturbance set's worst case (q_w_worst_<S>, q_w_worst_linf_<S>) is a reduction of its
    // members, which the sets' metadata holds, not a disturbance of its own.
    const std::string worst = linf ? "q_w_worst_linf_" : "q_w_worst_";
    if (name.starts_with(worst) &&
        metadata_value(metadata, "gwsweep.disturbance_set." + name.substr(worst.size())))
      continue;
    const std::string d = name.substr(prefix.size());
    column(name, PhysicalType::float64, "a stored metric");
    WrenchSource source;
    const std::string key = "gwsweep.disturbance." + d;
    if (const std::string* fixed = metadata_value(metadata, key)) {
      source.fixed = parse_wrench(d, *fixed);
      if (!source.fixed)
        fail("metadata " + key + " is not a wrench fx,fy,fz,tx,ty,tz of finite numbers: '" +
             *fixed + "'");
    } else {
      if (!find_column(schema_, "wrench_" + d + "_fx"))
        fail("disturbance " + d + " has neither wrench_" + d + "_* columns nor metadata " + key +
             " (its wrench)" + kOlderFile);
      for (int k = 0; k < 6; ++k)
        source.columns[k] = column("wrench_" + d + "_" + kWrenchAxes[k], PhysicalType::float64,
                                   "the wrench of " + d);
    }
    disturbance_names_.push_back(d);
    q_w_columns_.push_back(c);
    wrenches_.push_back(std::move(source));
  }
}

ResultRowGrasp ResultRowGrasps::rebuild(std::size_t row) const {
  if (row >= rows_.num_rows())
    throw std::out_of_range(source_ + ": row " + std::to_string(row) + " of " +
                            std::to_string(rows_.num_rows()));
  const auto number = [&](std::size_t c) { return rows_.values<double>(c)[row]; };
  ResultRowGrasp out;
  out.row = row;
  out.sample = rows_.values<std::int64_t>(sample_)[row];
  out.grid_point = rows_.values<std::int32_t>(grid_point_)[row];
  if (trial_) out.trial = rows_.values<std::string>(*trial_)[row];
  if (replicate_) out.replicate = rows_.values<std::int32_t>(*replicate_)[row];
  out.status = rows_.values<std::string>(status_)[row];
  out.fingers = fingers_;
  for (const auto& c : finger_columns_) {
    Contact contact;
    contact.point = Vec3(number(c[0]), number(c[1]), number(c[2]));
    contact.normal = Vec3(number(c[3]), number(c[4]), number(c[5]));
    contact.mu = number(c[6]);
    out.contacts.push_back(contact);
  }
  out.options = options_;
  for (std::size_t k = 0; k < wrenches_.size(); ++k) {
    const WrenchSource& w = wrenches_[k];
    if (w.fixed) {
      out.disturbances.push_back(*w.fixed);
      continue;
    }
    Disturbance d;
    d.name = disturbance_names_[k];
    d.force = Vec3(number(w.columns[0]), number(w.columns[1]), number(w.columns[2]));
    d.torque = Vec3(number(w.columns[3]), number(w.columns[4]), number(w.columns[5]));
    out.disturbances.push_back(std::move(d));
  }
  out.force_closure = rows_.values<bool>(force_closure_)[row];
  out.q_eps = number(q_eps_);
  if (options_.norm == GwsNorm::linf) {
    out.q_eps_signed = out.q_eps;
    out.n_facets = -1;
  } else {
    out.q_eps_signed = number(q_eps_signed_);
    out.n_facets = rows_.values<std::int32_t>(n_facets_)[row];
  }
  for (std::size_t c : q_w_columns_) out.q_w.push_back(number(c));
  return out;
}

}  // namespace gwsweep
