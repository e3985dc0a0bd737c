"""run_study writes the file `gwsweep run` writes, byte for byte, with a progress bar or a
callback; read_results gives its columns as the values summarize works from and exports; errors
in a study file raise InputError with the CLI's message."""

import importlib.util

import numpy as np
import pytest

import gwsweep
from conftest import EXAMPLES, cli_error, number, parse_table, run_cli, same_double

# A small study: 2 mu x 2 marker noises x 40 samples = 160 rows, 3 row groups of 64.
STUDY = """\
seed = 7
object = "{object}"
samples_per_point = 40

[contact]
model = "pcwf"
edges = 8

[space]
kind = "6d"

[grasp]
markers = [
  {{finger = "thumb",  position = [-41.35, 0.0, -15.05]}},
  {{finger = "index",  position = [20.67, 35.81, -15.05]}},
  {{finger = "middle", position = [20.67, -35.81, -15.05]}},
]

[disturbances]
names = ["D1", "D4"]

[sweep]
mu = [0.3, 0.7]
marker_sigma = [0, 2]
"""
ROWS = 160
ROW_GROUP_ROWS = 64


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    folder = tmp_path_factory.mktemp("study")
    path = folder / "small.toml"
    path.write_text(STUDY.format(object=EXAMPLES / "objects" / "reference_apparatus.toml"))
    cli_out = folder / "cli.parquet"
    run_cli("run", path, "--out", cli_out, "--row-group-rows", ROW_GROUP_ROWS, "--quiet")
    return path, cli_out


@pytest.mark.parametrize("threads", [1, 2])
def test_run_study_writes_the_cli_file(study, tmp_path, threads):
    path, cli_out = study
    out = tmp_path / "py.parquet"
    result = gwsweep.run_study(path, out, threads=threads, row_group_rows=ROW_GROUP_ROWS)
    assert result["samples_written"] == ROWS and result["total_samples"] == ROWS
    assert out.read_bytes() == cli_out.read_bytes()


def test_progress_callback_sees_every_row_in_order(study, tmp_path):
    path, _ = study
    calls = []
    gwsweep.run_study(path, tmp_path / "p.parquet", row_group_rows=ROW_GROUP_ROWS,
                      progress=lambda done, total: calls.append((done, total)))
    assert calls, "the callback was never called"
    assert all(total == ROWS for _, total in calls)
    done = [d for d, _ in calls]
    assert done == sorted(done) and done[-1] == ROWS


def test_progress_bar_on_stderr(study, tmp_path, capsys):
    path, _ = study
    gwsweep.run_study(path, tmp_path / "bar.parquet", progress=True)
    err = capsys.readouterr().err
    assert err.endswith("100%%  %d/%d samples\n" % (ROWS, ROWS)), err


def test_an_exception_in_the_callback_stops_the_run(study, tmp_path):
    path, _ = study
    out = tmp_path / "stopped.parquet"

    def stop(done, total):
        raise RuntimeError("stop here at %d" % done)

    with pytest.raises(RuntimeError, match="stop here at"):
        gwsweep.run_study(path, out, progress=stop, row_group_rows=ROW_GROUP_ROWS)
    assert not out.exists()  # no half-written result file under the final name


def test_read_results_matches_summarize(study, tmp_path):
    _, cli_out = study
    columns = gwsweep.read_results(cli_out)
    assert all(len(v) == ROWS for v in columns.values())
    assert columns["q_eps"].dtype == np.float64 and columns["force_closure"].dtype == np.bool_
    summary_csv = tmp_path / "summary.csv"
    run_cli("summarize", cli_out, "--by", "grid_mu", "--metrics", "q_eps,q_w_D1",
            "--resamples", 100, "--out", summary_csv)
    rows = parse_table(summary_csv.read_text())
    assert rows, "summarize wrote no rows"
    for row in rows:
        mu = number(row["grid_mu"])
        group = columns["grid_mu"] == mu
        metric = columns[row["metric"]][group]
        finite = metric[np.isfinite(metric)]
        assert int(row["n"]) == group.sum()
        assert int(row["n_finite"]) == len(finite)
        assert number(row["force_closure_fraction"]) == pytest.approx(
            columns["force_closure"][group].mean(), rel=1e-15)
        assert (row["has_mean"] == "true") == (len(finite) > 0)
        if len(finite):
            # Another summation order: equal to rounding, not to the bit.
            assert number(row["mean"]) == pytest.approx(finite.mean(), rel=1e-12)
        assert number(row["median"]) == pytest.approx(np.median(metric), rel=1e-12)


def test_read_results_of_summarize_parquet_equals_its_csv(study, tmp_path):
    _, cli_out = study
    for extension in ("csv", "parquet"):
        run_cli("summarize", cli_out, "--by", "grid_mu,grid_marker_sigma", "--resamples", 100,
                "--out", tmp_path / ("s." + extension))
    csv_rows = parse_table((tmp_path / "s.csv").read_text())
    columns = gwsweep.read_results(tmp_path / "s.parquet")
    assert list(columns) == list(csv_rows[0])
    for name, values in columns.items():
        for i, row in enumerate(csv_rows):
            if values.dtype == np.float64:
                # An undefined statistic is an empty CSV cell, and 0 beside has_mean / has_sd =
                # false in the Parquet table.
                text = row[name]
                assert same_double(values[i], number(text) if text else 0.0), (name, i)
            else:
                assert str(values[i]).lower() == row[name].lower(), (name, i)


@pytest.mark.skipif(importlib.util.find_spec("pandas") is None, reason="pandas not installed")
def test_read_results_as_frame(study):
    _, cli_out = study
    frame = gwsweep.read_results(cli_out, as_frame=True)
    assert list(frame.columns) == list(gwsweep.read_results(cli_out)) and len(frame) == ROWS


@pytest.mark.skipif(importlib.util.find_spec("pandas") is not None, reason="pandas installed")
def test_read_results_as_frame_without_pandas_says_what_to_install(study):
    _, cli_out = study
    with pytest.raises(ImportError, match="needs pandas"):
        gwsweep.read_results(cli_out, as_frame=True)


def test_bad_study_raises_the_cli_message(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(STUDY.format(object=EXAMPLES / "objects" / "reference_apparatus.toml")
                   .replace("samples_per_point = 40", "samples_per_point = -3"))
    expected = cli_error("run", bad, "--out", tmp_path / "x.parquet")
    assert str(bad) in expected
    with pytest.raises(gwsweep.InputError) as error:
        gwsweep.run_study(bad, tmp_path / "y.parquet")
    assert str(error.value) == expected


def test_not_a_parquet_file_raises_the_cli_message(tmp_path):
    text = tmp_path / "table.parquet"
    text.write_text("grasp,q_eps\ng1,0.5\n")
    expected = cli_error("summarize", text)
    with pytest.raises(RuntimeError) as error:
        gwsweep.read_results(text)
    assert str(error.value) == expected


def test_ctrl_c_stops_at_a_checkpoint_and_resume_finishes_the_same_file(study, tmp_path):
    import signal
    import threading

    path, cli_out = study
    out = tmp_path / "interrupted.parquet"

    def interrupt_once(done, total):
        # SIGINT to the calling thread (the one that writes), delivered before pthread_kill
        # returns: the run stops at the checkpoint that ends this row group.
        if done == ROW_GROUP_ROWS:
            signal.pthread_kill(threading.get_ident(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt, match="interrupted after %d of %d samples" %
                       (ROW_GROUP_ROWS, ROWS)):
        gwsweep.run_study(path, out, progress=interrupt_once, row_group_rows=ROW_GROUP_ROWS)
    assert not out.exists() and (tmp_path / "interrupted.parquet.partial").exists()
    result = gwsweep.run_study(path, out, resume=True, row_group_rows=ROW_GROUP_ROWS)
    assert result["resumed_from"] == ROW_GROUP_ROWS
    assert out.read_bytes() == cli_out.read_bytes()
