"""disturbance_sets= gives eval --disturbance-set's three columns per set, bit for bit, for both
norms, in evaluate and evaluate_batch; the reduction equals an independent one over the members'
own Q_w (each member evaluated as a plain disturbance); bad sets are refused naming the set."""

import math

import numpy as np
import pytest

import gwsweep
from conftest import EXAMPLES, number, parse_table, read_grasps_csv, run_cli, same_double
from test_evaluate import random_tripods, write_grasps_csv

TRIPODS = EXAMPLES / "grasps" / "tripod_sphere.csv"
WEIGHT = [0, 0, -1.962, 0, 0, 0]
TWIST = [0, 0, 0, 0, 0, 50]
# A box of forces around the weight (its 8 corners, as a polytope) and a list with a member
# that the random grasps often cannot resist.
BOX = [[x, y, -2 + z, 0, 0, 0] for x in (-0.3, 0.3) for y in (-0.3, 0.3) for z in (-0.5, 0.5)]
MIXED = [WEIGHT, TWIST, [1, -0.5, 0, 20, 0, 5]]


def wrench_text(wrenches):
    return ";".join(",".join(repr(float(v)) for v in w) for w in wrenches)


@pytest.mark.parametrize("norm", ["l1", "linf"])
def test_sets_equal_eval_disturbance_set(tmp_path, norm):
    points, normals, mu = random_tripods(50, seed=31)
    path = tmp_path / "random.csv"
    write_grasps_csv(path, points, normals, mu)
    # eval labels sets given inline by their position: "0", "1" (docs/cli.md).
    table = parse_table(run_cli("eval", path, "--torque-scale", 40, "--norm", norm,
                                "--disturbance", ",".join(map(str, WEIGHT)),
                                "--disturbance-set", "polytope:" + wrench_text(BOX),
                                "--disturbance-set", "list:" + wrench_text(MIXED)).stdout)
    sets = {"0": ("polytope", np.array(BOX)), "1": MIXED}
    batch = gwsweep.evaluate_batch(points, normals, mu=mu, torque_scale=40, norm=norm,
                                   disturbances=[WEIGHT], disturbance_sets=sets, threads=2)
    infix = "_linf_" if norm == "linf" else "_"
    q_w = "q_w_linf" if norm == "linf" else "q_w"
    columns = ["%s%s%s" % (m, infix, s) for s in ("0", "1")
               for m in ("q_w_worst", "resisted_fraction", "tws_scale")]
    assert batch[q_w].shape == (len(table), 1)  # the members are not returned one by one
    fractions = set()
    for g, row in enumerate(table):
        one = gwsweep.evaluate(points[g], normals[g], mu=mu[g], torque_scale=40, norm=norm,
                               disturbances=[WEIGHT], disturbance_sets=sets)
        assert same_double(one[q_w][0], number(row[q_w + "_0"]))
        for c in columns:
            assert same_double(batch[c][g], number(row[c])), (g, c)
            assert same_double(one[c], number(row[c])), (g, c)
        fractions.add(one["resisted_fraction%s1" % infix])
    assert len(fractions) > 1  # grasps that resist all, some and none of MIXED are exercised


@pytest.mark.parametrize("norm", ["l1", "linf"])
def test_reduction_equals_the_members_own_q_w(norm):
    # Independently of the set code: evaluate the members as plain disturbances and reduce here.
    points, normals, mu = random_tripods(80, seed=5)
    q_w = "q_w_linf" if norm == "linf" else "q_w"
    infix = "_linf_" if norm == "linf" else "_"
    members = gwsweep.evaluate_batch(points, normals, mu=mu, torque_scale=40, norm=norm,
                                     disturbances=MIXED)[q_w]
    sets = gwsweep.evaluate_batch(points, normals, mu=mu, torque_scale=40, norm=norm,
                                  disturbance_sets={"task": MIXED})
    assert sets[q_w].shape == (80, 0)
    for g in range(80):
        worst = max(members[g])
        assert same_double(sets["q_w_worst%stask" % infix][g], worst)
        assert sets["resisted_fraction%stask" % infix][g] == np.isfinite(members[g]).sum() / 3
        expected_scale = 0.0 if math.isinf(worst) else 1.0 / worst
        assert same_double(sets["tws_scale%stask" % infix][g], expected_scale)


def test_equatorial_tripod_closed_form():
    # The weight needs 1.962 / mu = 3.924 N, the twist 50 / (40 mu) = 2.5 N: the worst is the
    # weight, and the set scaled by 1 / 3.924 just fits.
    points, normals, _ = read_grasps_csv(TRIPODS)["equator_tripod"]
    r = gwsweep.evaluate(points, normals, torque_scale=40, disturbance_sets={"both": [WEIGHT, TWIST]})
    assert r["q_w_worst_both"] == pytest.approx(3.924, rel=1e-12)
    assert r["resisted_fraction_both"] == 1.0
    assert r["tws_scale_both"] == pytest.approx(1 / 3.924, rel=1e-12)
    # One member (a single wrench given as shape (6,)) is a set too.
    one = gwsweep.evaluate(points, normals, torque_scale=40, disturbance_sets={"w": WEIGHT})
    assert one["q_w_worst_w"] == pytest.approx(3.924, rel=1e-12)


@pytest.mark.parametrize("sets,kind,message", [
    ({"s": np.zeros((0, 6))}, ValueError, "disturbance_sets['s']: the set is empty"),
    ({"s": [[1, 2, 3]]}, ValueError, "disturbance_sets['s']: expected shape (n, 6)"),
    ({"s": ("cone", [WEIGHT])}, ValueError, "disturbance_sets['s'] kind"),
    ({"s": ("list", [WEIGHT], 3)}, ValueError, "expected (kind, wrenches)"),
    ({"s": [[0, 0, math.nan, 0, 0, 0]]}, ValueError, "disturbance_sets['s']"),
    ({"s": np.zeros((4097, 6))}, ValueError, "4097 members, more than 4096"),
    ({"": [WEIGHT]}, ValueError, "a name is empty"),
    ({"a,b": [WEIGHT]}, ValueError, "commas"),
    ({3: [WEIGHT]}, TypeError, "the names must be strings"),
    ([WEIGHT], TypeError, "expected a dict"),
])
def test_bad_sets_are_refused_naming_the_set(sets, kind, message):
    points, normals, _ = read_grasps_csv(TRIPODS)["equator_tripod"]
    with pytest.raises(kind) as error:
        gwsweep.evaluate(points, normals, torque_scale=40, disturbance_sets=sets)
    assert message in str(error.value)
