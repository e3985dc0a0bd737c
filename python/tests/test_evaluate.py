"""evaluate and evaluate_batch give the doubles `gwsweep eval` prints for the same grasps and
options, to the last bit (inf where a disturbance cannot be resisted), for every contact model
and space; the batch equals a loop of single calls on any number of threads."""

import math

import numpy as np
import pytest

import gwsweep
from conftest import EXAMPLES, number, parse_table, read_grasps_csv, run_cli, same_double

TRIPODS = EXAMPLES / "grasps" / "tripod_sphere.csv"
WEIGHT_AND_TWIST = [[0, 0, -1.962, 0, 0, 0], [0, 0, 0, 0, 0, 50]]


def disturbance_options(disturbances):
    options = []
    for d in disturbances:
        options += ["--disturbance", ",".join(repr(float(v)) for v in d)]
    return options


def assert_row_equals(result, row, k):
    """One grasp's result against its eval row, every double bit for bit."""
    assert result["force_closure"] == (row["force_closure"] == "1")
    assert same_double(result["q_eps"], number(row["q_eps"]))
    assert same_double(result["q_eps_signed"], number(row["q_eps_signed"]))
    assert result["n_facets"] == int(row["n_facets"])
    assert len(result["q_w"]) == k
    for j in range(k):
        assert same_double(result["q_w"][j], number(row["q_w_%d" % j])), (row["grasp"], j)


# Option sets as (keywords for evaluate, the same options on eval's command line).
OPTION_SETS = [
    ({}, []),
    ({"model": "pcwf", "edges": 5, "mu": 0.7}, ["--model", "pcwf", "--edges", "5", "--mu", "0.7"]),
    ({"model": "sfc", "torsion_length": 3.2}, ["--model", "sfc", "--torsion-length", "3.2"]),
    ({"model": "sfc", "torsion_length": 2, "sampling": "graspit"},
     ["--model", "sfc", "--torsion-length", "2", "--sampling", "graspit"]),
    ({"model": "frictionless"}, ["--model", "frictionless"]),
    ({"space": "slice", "free": "fz,tx,ty", "slice_at": [0.1, 0, 0]},
     ["--space", "slice", "--free", "fz,tx,ty", "--slice-at", "0.1,0,0"]),
    ({"space": "projection", "free": ("fx", "fy", "tz")},
     ["--space", "projection", "--free", "fx,fy,tz"]),
    ({"count_facets": False, "ref": [0, 0, -10]}, ["--no-facet-count", "--ref", "0,0,-10"]),
]


@pytest.mark.parametrize("keywords,cli_options", OPTION_SETS)
def test_bundled_tripods_equal_eval(keywords, cli_options):
    table = parse_table(run_cli("eval", TRIPODS, "--torque-scale", 40, *cli_options,
                                *disturbance_options(WEIGHT_AND_TWIST)).stdout)
    grasps = read_grasps_csv(TRIPODS)
    assert [r["grasp"] for r in table] == list(grasps)
    others = {key: value for key, value in keywords.items() if key != "mu"}
    for row in table:
        points, normals, _ = grasps[row["grasp"]]
        result = gwsweep.evaluate(np.array(points), np.array(normals),
                                  mu=keywords.get("mu", 0.5), torque_scale=40,
                                  disturbances=WEIGHT_AND_TWIST, **others)
        assert_row_equals(result, row, len(WEIGHT_AND_TWIST))


def test_equatorial_tripod_closed_form():
    # 1.962 N with mu = 0.5 needs 1.962 / 0.5 N of normal force; the twist 50 / (40 * 0.5) N.
    points, normals, _ = read_grasps_csv(TRIPODS)["equator_tripod"]
    r = gwsweep.evaluate(points, normals, torque_scale=40, disturbances=WEIGHT_AND_TWIST)
    assert r["force_closure"] is True
    assert r["q_w"] == pytest.approx([3.924, 2.5], rel=1e-12)
    # The tripod at latitude 30 degrees cannot push up: no closure, the weight not resisted.
    points, normals, _ = read_grasps_csv(TRIPODS)["lat30_tripod"]
    r = gwsweep.evaluate(points, normals, torque_scale=40, disturbances=WEIGHT_AND_TWIST)
    assert r["force_closure"] is False and r["q_eps"] == 0.0 and math.isinf(r["q_w"][0])


def random_tripods(n, seed):
    """n random 3-contact grasps on a sphere of radius 40 mm: unit inward normals scaled by odd
    lengths (the module and the reader normalise alike), and a mu per contact."""
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n, 3, 3))
    u /= np.linalg.norm(u, axis=2, keepdims=True)
    points = 40 * u
    normals = -u * rng.uniform(0.5, 3.0, size=(n, 3, 1))
    mu = rng.uniform(0.1, 1.2, size=(n, 3))
    return points, normals, mu


def write_grasps_csv(path, points, normals, mu):
    with open(path, "w") as f:
        f.write("grasp,x,y,z,nx,ny,nz,mu\n")
        for g in range(points.shape[0]):
            for c in range(points.shape[1]):
                # repr(): the shortest text that reads back to the same double.
                values = list(points[g, c]) + list(normals[g, c]) + [mu[g, c]]
                f.write("g%d,%s\n" % (g, ",".join(repr(float(v)) for v in values)))


@pytest.fixture(scope="module")
def random_batch(tmp_path_factory):
    points, normals, mu = random_tripods(400, seed=17)
    path = tmp_path_factory.mktemp("batch") / "random.csv"
    write_grasps_csv(path, points, normals, mu)
    disturbances = [[0, 0, -2, 0, 0, 0], [1, -0.5, 0, 20, 0, 5], [0, 0, 0, 0, 0, 0]]
    table = parse_table(run_cli("eval", path, "--torque-scale", 40, "--space", "projection",
                                *disturbance_options(disturbances)).stdout)
    return points, normals, mu, disturbances, table


@pytest.mark.parametrize("threads", [1, 2, 0])
def test_batch_equals_eval(random_batch, threads):
    points, normals, mu, disturbances, table = random_batch
    r = gwsweep.evaluate_batch(points, normals, mu=mu, torque_scale=40, space="projection",
                               disturbances=disturbances, threads=threads)
    assert r["q_w"].shape == (len(table), 3) and r["force_closure"].dtype == np.bool_
    assert 0 < r["force_closure"].sum() < len(table)  # both outcomes are exercised
    for g, row in enumerate(table):
        one = {key: r[key][g] for key in r}
        assert_row_equals(one, row, len(disturbances))


def test_batch_equals_loop_of_single_calls(random_batch):
    points, normals, mu, disturbances, _ = random_batch
    batch = gwsweep.evaluate_batch(points, normals, mu=mu, torque_scale=40,
                                   disturbances=disturbances)
    for g in range(points.shape[0]):
        one = gwsweep.evaluate(points[g], normals[g], mu=mu[g], torque_scale=40,
                               disturbances=disturbances)
        assert one["force_closure"] == batch["force_closure"][g]
        assert one["n_facets"] == batch["n_facets"][g]
        for key in ("q_eps", "q_eps_signed"):
            assert same_double(one[key], batch[key][g])
        assert all(same_double(a, b) for a, b in zip(one["q_w"], batch["q_w"][g]))


def test_inputs_of_other_dtypes_and_layouts_give_the_same_numbers(random_batch):
    points, normals, mu, disturbances, _ = random_batch
    reference = gwsweep.evaluate_batch(points, normals, mu=mu, torque_scale=40)
    # Fortran order and a strided view are copied to C order; the numbers do not change.
    strided = np.asfortranarray(np.repeat(points, 2, axis=0))[::2]
    assert np.array_equal(strided, points)
    r = gwsweep.evaluate_batch(strided, normals, mu=mu, torque_scale=40)
    assert np.array_equal(r["q_eps"], reference["q_eps"])
    # Integer arrays convert exactly.
    r = gwsweep.evaluate(np.array([[40, 0, 0], [-40, 0, 0]]), np.array([[-1, 0, 0], [1, 0, 0]]),
                         torque_scale=40)
    assert r["n_facets"] == 0 and r["force_closure"] is False


def test_no_disturbances_gives_an_empty_q_w():
    points, normals, _ = random_tripods(3, seed=1)
    r = gwsweep.evaluate_batch(points, normals, torque_scale=40)
    assert r["q_w"].shape == (3, 0)


def assert_linf_row_equals(result, row, k):
    """One grasp's norm='linf' result against its `eval --norm linf` row, bit for bit."""
    assert set(result) == {"force_closure", "q_eps_linf", "q_w_linf"}
    assert result["force_closure"] == (row["force_closure"] == "1")
    assert same_double(result["q_eps_linf"], number(row["q_eps_linf"]))
    assert len(result["q_w_linf"]) == k
    for j in range(k):
        assert same_double(result["q_w_linf"][j], number(row["q_w_linf_%d" % j])), (row["grasp"], j)


LINF_OPTION_SETS = [
    ({}, []),
    ({"model": "sfc", "torsion_length": 3.2}, ["--model", "sfc", "--torsion-length", "3.2"]),
    ({"space": "slice", "free": "fz,tx,ty", "slice_at": [0.1, 0, 0]},
     ["--space", "slice", "--free", "fz,tx,ty", "--slice-at", "0.1,0,0"]),
    ({"space": "projection", "free": ("fx", "fy", "tz")},
     ["--space", "projection", "--free", "fx,fy,tz"]),
]


@pytest.mark.parametrize("keywords,cli_options", LINF_OPTION_SETS)
def test_linf_equals_eval_norm_linf(tmp_path, keywords, cli_options):
    points, normals, mu = random_tripods(60, seed=23)
    path = tmp_path / "random.csv"
    write_grasps_csv(path, points, normals, mu)
    disturbances = WEIGHT_AND_TWIST + [[1, -0.5, 0, 20, 0, 5]]
    table = parse_table(run_cli("eval", path, "--torque-scale", 40, "--norm", "linf",
                                *cli_options, *disturbance_options(disturbances)).stdout)
    batch = gwsweep.evaluate_batch(points, normals, mu=mu, torque_scale=40, norm="linf",
                                   disturbances=disturbances, threads=2, **keywords)
    assert 0 < batch["force_closure"].sum() < len(table)  # both outcomes are exercised
    for g, row in enumerate(table):
        assert_linf_row_equals({key: batch[key][g] for key in batch}, row, len(disturbances))
        one = gwsweep.evaluate(points[g], normals[g], mu=mu[g], torque_scale=40, norm="linf",
                               disturbances=disturbances, **keywords)
        assert_linf_row_equals(one, row, len(disturbances))


def test_linf_equatorial_tripod_shares_the_weight_equally():
    # Equal normal forces are L1-optimal here, so the strongest finger carries a third.
    points, normals, _ = read_grasps_csv(TRIPODS)["equator_tripod"]
    l1 = gwsweep.evaluate(points, normals, torque_scale=40, disturbances=WEIGHT_AND_TWIST)
    linf = gwsweep.evaluate(points, normals, torque_scale=40, disturbances=WEIGHT_AND_TWIST,
                            norm="linf")
    assert linf["q_w_linf"] == pytest.approx(l1["q_w"] / 3, rel=1e-9)
