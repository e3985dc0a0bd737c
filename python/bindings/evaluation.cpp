// gwsweep.evaluate (one grasp) and gwsweep.evaluate_batch (N grasps of C contacts each, on all
// threads with the GIL released). Contacts are checked and built as the grasps CSV reader builds
// them (coordinates within +-1e6 mm, normals normalised by unit_inward_normal, mu in [0, 1000]),
// and evaluated by GraspEvaluator, as `gwsweep eval` evaluates them, so a grasp gets the doubles
// that eval prints for it.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings/array_args.hpp"
#include "bindings/bindings.hpp"
#include "bindings/eval_settings.hpp"
#include "engine/evaluation/disturbance_sets.hpp"
#include "engine/formats/eval_table.hpp"
#include "engine/formats/grasp_csv.hpp"
#include "engine/formats/input_limits.hpp"
#include "jobs/grasp_batch.hpp"

namespace py = pybind11;

namespace gwsweep::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style>;

// How far from 1 the length of a normal may be with normalize=False: a few ulps of rounding in
// a normal that was computed as unit (project_markers' normals), nothing a real mistake gives.
constexpr double kUnitNormalTolerance = 1e-12;

// The contacts of one call: checked arrays of `grasps` x `per_grasp` contacts, read grasp by
// grasp (on the evaluating threads for a batch) by fill().
struct ContactArrays {
  std::size_t grasps = 1;
  std::size_t per_grasp = 0;
  DoubleArray points, normals, mu;  // kept alive: fill() reads their memory
  bool scalar_mu = true;
  bool normalize = true;

  // Grasp g's contacts as the grasps CSV reader makes them. Only reads the arrays, so it runs
  // without the GIL, on several threads at once.
  void fill(std::size_t g, std::vector<Contact>& contacts) const {
    contacts.resize(per_grasp);
    const double* p = points.data() + 3 * g * per_grasp;
    const double* n = normals.data() + 3 * g * per_grasp;
    const double* m = mu.data() + (scalar_mu ? 0 : g * per_grasp);
    for (std::size_t c = 0; c < per_grasp; ++c, p += 3, n += 3) {
      const Vec3 given(n[0], n[1], n[2]);
      Contact& contact = contacts[c];
      contact.point = Vec3(p[0], p[1], p[2]);
      if (normalize) {
        const std::optional<Vec3> unit = unit_inward_normal(given);
        if (!unit)
          throw std::logic_error("evaluate: a normal passed its check but has no direction");
        contact.normal = *unit;
      } else {
        contact.normal = given;
      }
      contact.mu = scalar_mu ? m[0] : m[c];
    }
  }
};

// The shapes, and every value against the limits the grasps CSV reader applies, before
// anything is evaluated: a ValueError names the first bad element.
void check_normals(const ContactArrays& a, const std::vector<std::size_t>& contact_shape) {
  const double* n = a.normals.data();
  const std::size_t count = a.grasps * a.per_grasp;
  for (std::size_t i = 0; i < count; ++i, n += 3) {
    const Vec3 given(n[0], n[1], n[2]);
    const double largest = given.cwiseAbs().maxCoeff();
    // Most normals are plainly long enough and far from overflow (the length lies in
    // [largest, sqrt(3) largest]); only the others need unit_inward_normal's verdict.
    const bool plainly_fine = largest >= 2 * kMinNormalLength && largest <= 1e300;
    if (!plainly_fine && !unit_inward_normal(given))
      throw py::value_error(element_name("normals", i, contact_shape) +
                            // As the grasps reader tells them apart.
                            (largest >= 1.0
                                 ? ": the normal is too long to normalise (its length overflows)"
                                 : ": the normal has zero length; it must point into the object"));
    if (!a.normalize && std::abs(given.stableNorm() - 1.0) > kUnitNormalTolerance)
      throw py::value_error(element_name("normals", i, contact_shape) +
                            ": not a unit vector (length " + std::to_string(given.stableNorm()) +
                            "), which normalize=False requires");
  }
}

ContactArrays contact_arrays(py::handle points_arg, py::handle normals_arg, py::handle mu_arg,
                             int grasp_dims, bool normalize) {
  ContactArrays out;
  out.normalize = normalize;
  out.points = numeric_array(points_arg, "points");
  out.normals = numeric_array(normals_arg, "normals");
  const char* expected = grasp_dims == 0 ? "(C, 3)" : "(N, C, 3)";
  const auto shape = shape_of(out.points);
  if (out.points.ndim() != grasp_dims + 2 || shape.back() != 3)
    throw py::value_error(std::string("points: expected shape ") + expected +
                          " (contact points in mm), got " + shape_text(shape));
  if (shape_of(out.normals) != shape)
    throw py::value_error("normals: expected the shape of points " + shape_text(shape) + ", got " +
                          shape_text(shape_of(out.normals)));
  out.grasps = grasp_dims == 0 ? 1 : shape[0];
  out.per_grasp = shape[shape.size() - 2];
  if (out.per_grasp == 0) throw py::value_error("points: a grasp needs at least one contact");
  if (out.per_grasp > input_limits::kMaxContactsPerGrasp)
    throw py::value_error(
        "points: " + std::to_string(out.per_grasp) + " contacts per grasp; at most " +
        std::to_string(input_limits::kMaxContactsPerGrasp) + " are allowed (docs/input-limits.md)");
  require_finite_within(out.points, "points", input_limits::kMaxCoordinateMm, "mm");
  require_finite_within(out.normals, "normals", std::numeric_limits<double>::max(), "");

  // mu: one number for every contact, or one per contact (the shape of points without its 3).
  out.mu = numeric_array(mu_arg, "mu");
  const std::vector<std::size_t> contact_shape(shape.begin(), shape.end() - 1);
  out.scalar_mu = out.mu.ndim() == 0;
  if (!out.scalar_mu && shape_of(out.mu) != contact_shape)
    throw py::value_error("mu: expected a number or an array of shape " +
                          shape_text(contact_shape) + " (one per contact), got shape " +
                          shape_text(shape_of(out.mu)));
  const double* m = out.mu.data();
  const auto mu_count = static_cast<std::size_t>(out.mu.size());
  for (std::size_t i = 0; i < mu_count; ++i) {
    if (std::isfinite(m[i]) && m[i] >= 0.0 && m[i] <= input_limits::kMaxMu) continue;
    const std::string where = out.scalar_mu ? "mu" : element_name("mu", i, contact_shape);
    throw py::value_error(where + " " +
                          (std::isfinite(m[i])
                               ? input_limits::range_problem(m[i], 0.0, input_limits::kMaxMu)
                               : std::string("is not finite")));
  }
  check_normals(out, contact_shape);
  return out;
}

EvalKeywords keywords(py::object torque_scale, py::object model, py::object edges,
                      py::object torsion_length, py::object sampling, py::object space,
                      py::object free, py::object slice_at, py::object ref, py::object disturbances,
                      py::object count_facets, py::object norm, py::object disturbance_sets) {
  return EvalKeywords{torque_scale, model,        edges, torsion_length,  sampling,
                      space,        free,         slice_at, ref,          disturbances,
                      count_facets, norm,         disturbance_sets};
}

// The evaluator's disturbance list: the plain ones (the q_w columns), then every set's members
// (reduced to the set's three metrics and not returned one by one), as eval does.
struct DisturbancePlan {
  std::vector<Disturbance> all;
  SetLayout layout;
  std::size_t plain = 0;
};

DisturbancePlan disturbance_plan(const EvalSettings& settings) {
  DisturbancePlan plan;
  plan.all = settings.disturbances;
  plan.plain = plan.all.size();
  plan.layout = append_set_members(plan.all, settings.sets);
  return plan;
}

// Each set's q_w_worst_<S>, resisted_fraction_<S>, tws_scale_<S> (the _linf_ forms for linf),
// eval's column names, from rows of the full q_w (row g at q_all[g * columns ...]).
void name_set_metrics(py::dict& out, const EvalSettings& settings, const DisturbancePlan& plan,
                      std::span<const double> q_all, std::size_t rows, bool scalar) {
  const std::size_t columns = plan.all.size();
  std::vector<SetMetrics> metrics(settings.sets.size());
  std::vector<DoubleArray> worst, fraction, scale;
  for (std::size_t s = 0; s < settings.sets.size(); ++s) {
    worst.emplace_back(static_cast<py::ssize_t>(rows));
    fraction.emplace_back(static_cast<py::ssize_t>(rows));
    scale.emplace_back(static_cast<py::ssize_t>(rows));
  }
  for (std::size_t g = 0; g < rows; ++g) {
    reduce_sets(plan.layout, q_all.subspan(g * columns, columns), metrics);
    for (std::size_t s = 0; s < metrics.size(); ++s) {
      worst[s].mutable_data()[g] = metrics[s].q_w_worst;
      fraction[s].mutable_data()[g] = metrics[s].resisted_fraction;
      scale[s].mutable_data()[g] = metrics[s].tws_scale;
    }
  }
  for (std::size_t s = 0; s < settings.sets.size(); ++s) {
    const SetColumnNames names =
        set_column_names(settings.sets[s].name, settings.options.norm == GwsNorm::linf);
    if (scalar) {
      out[py::str(names.q_w_worst)] = py::float_(worst[s].data()[0]);
      out[py::str(names.resisted_fraction)] = py::float_(fraction[s].data()[0]);
      out[py::str(names.tws_scale)] = py::float_(scale[s].data()[0]);
    } else {
      out[py::str(names.q_w_worst)] = worst[s];
      out[py::str(names.resisted_fraction)] = fraction[s];
      out[py::str(names.tws_scale)] = scale[s];
    }
  }
}

// Rows of `columns` values cut to their first `keep` (the plain disturbances' q_w).
void keep_plain_columns(const std::vector<double>& q_all, std::size_t rows, std::size_t columns,
                        std::size_t keep, double* out) {
  for (std::size_t g = 0; g < rows; ++g)
    std::copy_n(q_all.data() + g * columns, keep, out + g * keep);
}

// The metrics under eval's column names: q_eps, q_eps_signed, n_facets, q_w for l1;
// q_eps_linf and q_w_linf for linf, which has no signed Q_eps and counts no facets.
void name_metrics(py::dict& out, GwsNorm norm, py::object q_eps, py::object q_eps_signed,
                  py::object n_facets, py::object q_w) {
  if (norm == GwsNorm::linf) {
    out["q_eps_linf"] = q_eps;
    out["q_w_linf"] = q_w;
    return;
  }
  out["q_eps"] = q_eps;
  out["q_eps_signed"] = q_eps_signed;
  out["n_facets"] = n_facets;
  out["q_w"] = q_w;
}

// One grasp through the batch's code (one grasp, one thread), so that evaluate() and a row of
// evaluate_batch() are computed alike, down to the kernel's buffers.
py::dict evaluate_one(py::handle points, py::handle normals, py::handle mu, bool normalize,
                      const EvalKeywords& k) {
  const EvalSettings settings = eval_settings(k);
  const ContactArrays grasp = contact_arrays(points, normals, mu, 0, normalize);
  const DisturbancePlan plan = disturbance_plan(settings);
  const std::size_t columns = plan.all.size();
  std::uint8_t force_closure = 0;
  double q_eps = 0, q_eps_signed = 0;
  std::int64_t n_facets = 0;
  std::vector<double> q_all(columns);
  evaluate_grasp_batch(
      1, [&grasp](std::size_t g, std::vector<Contact>& contacts) { grasp.fill(g, contacts); },
      settings.options, plan.all,
      GraspBatchResults{{&force_closure, 1},
                        {&q_eps, 1},
                        {&q_eps_signed, 1},
                        {&n_facets, 1},
                        {q_all.data(), columns}},
      1);
  DoubleArray q_w(static_cast<py::ssize_t>(plan.plain));
  keep_plain_columns(q_all, 1, columns, plan.plain, q_w.mutable_data());
  py::dict out;
  out["force_closure"] = force_closure != 0;
  name_metrics(out, settings.options.norm, py::float_(q_eps), py::float_(q_eps_signed),
               py::int_(n_facets), q_w);
  name_set_metrics(out, settings, plan, q_all, 1, true);
  return out;
}

py::dict evaluate_many(py::handle points, py::handle normals, py::handle mu, bool normalize,
                       py::handle threads_arg, const EvalKeywords& k) {
  const EvalSettings settings = eval_settings(k);
  const int threads = integer_arg(threads_arg, "threads", 0, 1024);
  const ContactArrays batch = contact_arrays(points, normals, mu, 1, normalize);
  const std::size_t n = batch.grasps;
  const DisturbancePlan plan = disturbance_plan(settings);
  const std::size_t d = plan.plain;
  const std::size_t columns = plan.all.size();

  py::array_t<bool> force_closure(static_cast<py::ssize_t>(n));
  DoubleArray q_eps(static_cast<py::ssize_t>(n)), q_eps_signed(static_cast<py::ssize_t>(n));
  py::array_t<std::int64_t> n_facets(static_cast<py::ssize_t>(n));
  DoubleArray q_w({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(d)});
  // With sets, every member's q_w lands here first; without, straight into q_w.
  std::vector<double> q_all(settings.sets.empty() ? 0 : n * columns);
  static_assert(sizeof(bool) == sizeof(std::uint8_t));
  const GraspBatchResults results{
      {reinterpret_cast<std::uint8_t*>(force_closure.mutable_data()), n},
      {q_eps.mutable_data(), n},
      {q_eps_signed.mutable_data(), n},
      {n_facets.mutable_data(), n},
      settings.sets.empty() ? std::span<double>(q_w.mutable_data(), n * d)
                            : std::span<double>(q_all.data(), n * columns)};
  {
    // The arrays are owned here and nothing below touches a Python object.
    py::gil_scoped_release release;
    evaluate_grasp_batch(
        n, [&batch](std::size_t g, std::vector<Contact>& contacts) { batch.fill(g, contacts); },
        settings.options, plan.all, results, threads);
  }
  if (!settings.sets.empty()) keep_plain_columns(q_all, n, columns, d, q_w.mutable_data());
  py::dict out;
  out["force_closure"] = force_closure;
  name_metrics(out, settings.options.norm, q_eps, q_eps_signed, n_facets, q_w);
  if (!settings.sets.empty()) name_set_metrics(out, settings, plan, q_all, n, false);
  return out;
}

constexpr const char* kEvaluateDoc = R"(Force closure, Q_eps and Q_w of one grasp.

points, normals: arrays of shape (C, 3): contact points (mm) and INWARD normals (any nonzero
length; normalised as the grasps CSV reader does, unless normalize=False, which takes unit
normals as they are, e.g. project_markers' normals, exactly as `eval --markers` does).
mu: friction coefficient, one number or one per contact (shape (C,)), in [0, 1000].
torque_scale (required): rho in mm; torque coordinates are torque / rho.
ref: torque reference point c (mm), default (0, 0, 0).
model: 'pcwf' (default; edges, default 8), 'sfc' (torsion_length in mm, sampling 'parametric' or
'graspit') or 'frictionless'. space: '6d' (default), 'slice' (free, slice_at) or 'projection'
(free); free: three of fx fy fz tx ty tz (default 'fz,tx,ty'). disturbances: shape (k, 6), force
(N) and torque (N*mm about ref) acting on the object, one Q_w each. count_facets: False skips the
merged facet count (n_facets = -1), as --no-facet-count (l1 only). norm: 'l1' (default: the
total normal force is bounded) or 'linf' (each contact's normal force is bounded, as
`eval --norm linf`; docs/semantics.md section 10). disturbance_sets: a dict {name: wrenches} or
{name: (kind, wrenches)}, wrenches of shape (n, 6) as disturbances, kind 'list' (default: the
members) or 'polytope' (its vertices), as `eval --disturbance-set list:... / polytope:...`
(docs/norms-and-sets.md).

Returns a dict: force_closure (bool), q_eps, q_eps_signed (float), n_facets (int), q_w (array of
k floats; inf where the grasp cannot resist the disturbance); with norm='linf' force_closure,
q_eps_linf and q_w_linf instead (eval's names; no signed Q_eps, no facet count). Each set adds
q_w_worst_NAME (the largest member Q_w), resisted_fraction_NAME and tws_scale_NAME (1 / the
worst; 0 when a member is not resisted), q_w_worst_linf_NAME ... with norm='linf'. The numbers are those `gwsweep
eval` prints for the same grasp and options, to the last bit. Raises TypeError or ValueError
naming the argument (and element) that is wrong.)";

constexpr const char* kEvaluateBatchDoc =
    R"(evaluate() over N grasps of C contacts each, on all threads.

points, normals: shape (N, C, 3); mu: a number or shape (N, C); threads: 0 for OpenMP's default
(all cores, or OMP_NUM_THREADS). Other keywords as evaluate(). The GIL is released while the
grasps are evaluated. Returns a dict of arrays: force_closure (bool, N), q_eps and q_eps_signed
(float64, N), n_facets (int64, N), q_w (float64, (N, k)) (norm='linf': force_closure,
q_eps_linf (N), q_w_linf (N, k)), and each set's three arrays (N); row g equals evaluate() of grasp g, bit
for bit, for any number of threads.)";

}  // namespace

void bind_evaluation(py::module_& m) {
  m.def(
      "evaluate",
      [](py::object points, py::object normals, py::object mu, py::object torque_scale,
         py::object ref, py::object model, py::object edges, py::object torsion_length,
         py::object sampling, py::object space, py::object free, py::object slice_at,
         py::object disturbances, py::object count_facets, py::object norm,
         py::object disturbance_sets, bool normalize) {
        return evaluate_one(points, normals, mu, normalize,
                            keywords(torque_scale, model, edges, torsion_length, sampling, space,
                                     free, slice_at, ref, disturbances, count_facets, norm,
                                     disturbance_sets));
      },
      kEvaluateDoc, py::arg("points"), py::arg("normals"), py::kw_only(), py::arg("mu") = 0.5,
      py::arg("torque_scale") = py::none(), py::arg("ref") = py::none(),
      py::arg("model") = py::none(), py::arg("edges") = py::none(),
      py::arg("torsion_length") = py::none(), py::arg("sampling") = py::none(),
      py::arg("space") = py::none(), py::arg("free") = py::none(), py::arg("slice_at") = py::none(),
      py::arg("disturbances") = py::none(), py::arg("count_facets") = py::none(),
      py::arg("norm") = py::none(), py::arg("disturbance_sets") = py::none(),
      py::arg("normalize") = true);
  m.def(
      "evaluate_batch",
      [](py::object points, py::object normals, py::object mu, py::object torque_scale,
         py::object ref, py::object model, py::object edges, py::object torsion_length,
         py::object sampling, py::object space, py::object free, py::object slice_at,
         py::object disturbances, py::object count_facets, py::object norm,
         py::object disturbance_sets, bool normalize, py::object threads) {
        return evaluate_many(points, normals, mu, normalize, threads,
                             keywords(torque_scale, model, edges, torsion_length, sampling, space,
                                      free, slice_at, ref, disturbances, count_facets, norm,
                                     disturbance_sets));
      },
      kEvaluateBatchDoc, py::arg("points"), py::arg("normals"), py::kw_only(), py::arg("mu") = 0.5,
      py::arg("torque_scale") = py::none(), py::arg("ref") = py::none(),
      py::arg("model") = py::none(), py::arg("edges") = py::none(),
      py::arg("torsion_length") = py::none(), py::arg("sampling") = py::none(),
      py::arg("space") = py::none(), py::arg("free") = py::none(), py::arg("slice_at") = py::none(),
      py::arg("disturbances") = py::none(), py::arg("count_facets") = py::none(),
      py::arg("norm") = py::none(), py::arg("disturbance_sets") = py::none(),
      py::arg("normalize") = true, py::arg("threads") = 0);
}

}  // namespace gwsweep::python
