"""project_markers and load_object give what `gwsweep eval --object ... --markers ...` uses: the
same contact points, normals and marker distances, and, evaluated with the object's frame and
named disturbances, the same metrics, bit for bit; a bad object file raises InputError with the
CLI's message."""

import csv

import numpy as np
import pytest

import gwsweep
from conftest import EXAMPLES, cli_error, number, parse_table, run_cli, same_double

CASES = [
    (EXAMPLES / "objects" / "reference_apparatus.toml",
     EXAMPLES / "markers" / "tripod_markers_sphere.csv"),
    (EXAMPLES / "objects" / "rounded_box.toml", EXAMPLES / "markers" / "tripod_markers_box.csv"),
]


def read_markers(path):
    """A markers CSV as (grasp names, finger names, array (N, F, 3)); '#' lines are comments."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    grasps = list(dict.fromkeys(r["grasp"] for r in rows))
    fingers = list(dict.fromkeys(r["finger"] for r in rows))
    markers = np.zeros((len(grasps), len(fingers), 3))
    for r in rows:
        markers[grasps.index(r["grasp"]), fingers.index(r["finger"])] = [
            float(r[c]) for c in ("mx", "my", "mz")]
    return grasps, fingers, markers


@pytest.mark.parametrize("object_file,markers_file", CASES)
def test_projection_and_metrics_equal_eval_markers(object_file, markers_file):
    table = parse_table(run_cli("eval", "--object", object_file, "--markers", markers_file,
                                "--disturbance", "all").stdout)
    grasps, fingers, markers = read_markers(markers_file)
    assert [r["grasp"] for r in table] == grasps
    projected = gwsweep.project_markers(object_file, markers)
    obj = gwsweep.load_object(object_file)
    names = list(obj["disturbances"])
    result = gwsweep.evaluate_batch(projected["points"], projected["normals"], normalize=False,
                                    mu=0.5, torque_scale=obj["torque_scale"],
                                    ref=obj["torque_reference"],
                                    disturbances=[obj["disturbances"][n] for n in names])
    for g, row in enumerate(table):
        for f, finger in enumerate(fingers):
            # eval prints a contact coordinate of -0 as 0: compared as numbers, not bits.
            for c, axis in enumerate("xyz"):
                assert projected["points"][g, f, c] == number(row["%s_%s" % (finger, axis)])
                assert projected["normals"][g, f, c] == number(row["%s_n%s" % (finger, axis)])
            assert same_double(projected["marker_distance"][g, f],
                               number(row[finger + "_marker_distance"]))
        assert result["force_closure"][g] == (row["force_closure"] == "1")
        for key in ("q_eps", "q_eps_signed"):
            assert same_double(result[key][g], number(row[key]))
        assert result["n_facets"][g] == int(row["n_facets"])
        for j, name in enumerate(names):
            assert same_double(result["q_w"][g, j], number(row["q_w_" + name])), (g, name)


def test_load_object_frame_and_disturbances():
    obj = gwsweep.load_object(EXAMPLES / "objects" / "reference_apparatus.toml")
    assert obj["surface"] == "sphere" and obj["mass_g"] == 300
    assert list(obj["torque_reference"]) == [0, 0, -60]
    assert obj["torque_scale"] == 100  # |c - s| + r, the default
    assert list(obj["disturbances"]) == ["D1", "D2", "D3", "D4"]
    # Every set is two 100 g weights: 1.962 N down.
    for wrench in obj["disturbances"].values():
        assert wrench.shape == (6,) and wrench[2] == pytest.approx(-1.962, rel=1e-15)
    assert list(obj["sites"]["bin5"]) == [-50, 0, -60]


def test_markers_keep_their_shape():
    sphere = EXAMPLES / "objects" / "reference_apparatus.toml"
    one = gwsweep.project_markers(sphere, [44, 0, 0])
    assert one["points"].shape == (3,) and one["marker_distance"].shape == ()
    assert list(one["points"]) == [40, 0, 0] and list(one["normals"]) == [-1, 0, 0]
    assert float(one["marker_distance"]) == 4


def test_bad_object_file_raises_the_cli_message(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('mass_g = 10\n[surface]\ntype = "sphere"\ncenter = [0, 0, 0]\nradius = -4\n')
    markers = EXAMPLES / "markers" / "tripod_markers_sphere.csv"
    expected = cli_error("eval", "--object", bad, "--markers", markers)
    assert str(bad) in expected and "radius" in expected
    with pytest.raises(gwsweep.InputError) as error:
        gwsweep.project_markers(bad, [[44, 0, 0]])
    assert str(error.value) == expected
    assert isinstance(error.value, ValueError)
    with pytest.raises(gwsweep.InputError) as error:
        gwsweep.load_object(bad)
    assert str(error.value) == expected


def test_missing_object_file_raises_the_cli_message(tmp_path):
    missing = tmp_path / "missing.toml"
    expected = cli_error("eval", "--object", missing, "--markers",
                         EXAMPLES / "markers" / "tripod_markers_sphere.csv")
    with pytest.raises(gwsweep.InputError) as error:
        gwsweep.load_object(missing)
    assert str(error.value) == expected


def test_bad_markers():
    sphere = EXAMPLES / "objects" / "reference_apparatus.toml"
    with pytest.raises(ValueError, match=r"markers\[1\]: the marker is at the sphere centre"):
        gwsweep.project_markers(sphere, [[44, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match=r"markers: expected shape \(\.\.\., 3\)"):
        gwsweep.project_markers(sphere, [[44, 0]])
    with pytest.raises(ValueError, match=r"markers\[0, 1\]: inf is not finite"):
        gwsweep.project_markers(sphere, [[44, np.inf, 0]])
    with pytest.raises(TypeError, match="object_file: expected a path"):
        gwsweep.project_markers(3, [[44, 0, 0]])
