"""Bad arguments give a TypeError or ValueError that names the argument (and the element of an
array), never a crash or a silently wrong number; options that do not apply are refused as the
CLI refuses them (count_facets with norm='linf' as --no-facet-count with --norm linf)."""

import numpy as np
import pytest

import gwsweep

S = np.sqrt(3) / 2
POINTS = np.array([[40, 0, 0], [-20, 40 * S, 0], [-20, -40 * S, 0]])
NORMALS = -POINTS / 40


def evaluate(**changes):
    arguments = dict(points=POINTS, normals=NORMALS, torque_scale=40)
    arguments.update(changes)
    return gwsweep.evaluate(arguments.pop("points"), arguments.pop("normals"), **arguments)


@pytest.mark.parametrize("changes,error,message", [
    ({"points": POINTS[:, :2]}, ValueError, r"points: expected shape \(C, 3\).*got \(3, 2\)"),
    ({"points": POINTS[None]}, ValueError, r"points: expected shape \(C, 3\)"),
    ({"normals": NORMALS[:2]}, ValueError, r"normals: expected the shape of points \(3, 3\)"),
    ({"points": np.zeros((0, 3)), "normals": np.zeros((0, 3))}, ValueError,
     "at least one contact"),
    ({"points": np.zeros((65, 3)), "normals": np.ones((65, 3))}, ValueError, "at most 64"),
    ({"points": POINTS.astype(str)}, TypeError, "points: expected real numbers.*dtype <U"),
    ({"points": POINTS + 0j}, TypeError, "points: expected real numbers.*complex"),
    ({"points": [[1, 2, 3], [4, 5]]}, ValueError, "points: not an array of numbers"),
    ({"points": np.where(np.eye(3, dtype=bool), np.nan, POINTS)}, ValueError,
     r"points\[0, 0\]: nan is not finite"),
    ({"points": POINTS * 1e5}, ValueError, r"points\[0, 0\]: 4e\+06 mm must be in \[-1e\+06, 1e\+06\]"),
    ({"normals": np.array([[-1, 0, 0], [0, 0, 0], [1, 0, 0]])}, ValueError,
     r"normals\[1\]: the normal has zero length"),
    ({"normals": np.full((3, 3), 1.7e308)}, ValueError, r"normals\[0\]: the normal is too long"),
    ({"mu": -0.1}, ValueError, r"mu must be in \[0, 1000\], got -0.1"),
    ({"mu": [0.5, 0.5]}, ValueError, r"mu: expected a number or an array of shape \(3,\)"),
    ({"mu": [0.5, float("inf"), 0.5]}, ValueError, r"mu\[1\] is not finite"),
    ({"torque_scale": None}, TypeError, "torque_scale is required"),
    ({"torque_scale": 0}, ValueError, r"torque_scale must be in \[1e-06, 1e\+06\]"),
    ({"torque_scale": "40"}, TypeError, "torque_scale: expected a number, got str"),
    ({"model": "soft"}, ValueError, "model: 'soft' is not one of 'frictionless', 'pcwf', 'sfc'"),
    ({"edges": 2}, ValueError, r"edges must be in \[3, 256\], got 2"),
    ({"edges": 8.0}, TypeError, "edges: expected an integer, got float"),
    ({"model": "sfc", "edges": 8}, ValueError, "edges applies only to model='pcwf'"),
    ({"torsion_length": 1}, ValueError, "torsion_length applies only to model='sfc'"),
    ({"sampling": "graspit"}, ValueError, "sampling applies only to model='sfc'"),
    ({"free": "fx,fy,fz"}, ValueError, "free applies only to space='slice' or 'projection'"),
    ({"space": "projection", "slice_at": [0, 0, 0]}, ValueError, "slice_at applies only"),
    ({"space": "slice", "free": "fz,fz,tx"}, ValueError, "free: the three coordinates must differ"),
    ({"space": "slice", "free": "fz,tx"}, ValueError, "free: expected three coordinate names"),
    ({"space": "slice", "free": "fz,tx,qq"}, ValueError, "free: 'qq' is not one of"),
    ({"ref": [0, 0]}, ValueError, r"ref: expected 3 numbers, got shape \(2,\)"),
    ({"disturbances": [[0, 0, -1]]}, ValueError, r"disturbances: expected shape \(k, 6\)"),
    ({"disturbances": [[0, 0, -1e13, 0, 0, 0]]}, ValueError,
     r"disturbances\[0, 2\]: -1e\+13 must be in \[-1e\+12, 1e\+12\]"),
    ({"count_facets": 1}, TypeError, "count_facets: expected True or False"),
    ({"norm": "linf", "count_facets": False}, ValueError,
     r"count_facets applies only to norm='l1' \(linf counts no facets\)"),
    ({"norm": "l2"}, ValueError, "norm: 'l2' is not one of 'l1', 'linf'"),
    ({"normalize": False, "normals": 2 * NORMALS}, ValueError,
     r"normals\[0\]: not a unit vector.*normalize=False"),
])
def test_bad_argument_names_it(changes, error, message):
    with pytest.raises(error, match=message):
        evaluate(**changes)


def test_norm_l1_is_the_default():
    a, b = evaluate(norm="l1"), evaluate()
    assert a["q_eps"] == b["q_eps"] and a["n_facets"] == b["n_facets"]


def test_batch_checks_its_shapes_and_threads():
    with pytest.raises(ValueError, match=r"points: expected shape \(N, C, 3\)"):
        gwsweep.evaluate_batch(POINTS, NORMALS, torque_scale=40)
    with pytest.raises(ValueError, match=r"mu: expected a number or an array of shape \(2, 3\)"):
        gwsweep.evaluate_batch(np.stack([POINTS] * 2), np.stack([NORMALS] * 2), mu=[0.5] * 3,
                               torque_scale=40)
    with pytest.raises(ValueError, match=r"normals\[1, 2\]: the normal has zero length"):
        normals = np.stack([NORMALS] * 2)
        normals[1, 2] = 0
        gwsweep.evaluate_batch(np.stack([POINTS] * 2), normals, torque_scale=40)
    with pytest.raises(ValueError, match=r"threads must be in \[0, 1024\]"):
        gwsweep.evaluate_batch(POINTS[None], NORMALS[None], torque_scale=40, threads=-1)
    # An empty batch is a valid batch of no grasps.
    r = gwsweep.evaluate_batch(np.zeros((0, 3, 3)), np.zeros((0, 3, 3)), torque_scale=40)
    assert r["q_eps"].shape == (0,)
