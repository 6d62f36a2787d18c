"""`eaoa batch` end to end on a 2-worker LocalCluster (loopback): checked plans, identical tables
whatever the number of workers, resumable, failures written as scenarios that reproduce them."""

from __future__ import annotations

import json

import pyarrow.parquet as pq
import pytest
import yaml

from eaoa import batch as B
from eaoa.batch.engine import PROGRESS, results_digest
from eaoa.cli.main import main
from eaoa.errors import NO_PLAN, EaoaError
from eaoa.scenario.load import load_scenario

METHODS = ["eaoa", "basic", "discard", "egcpp"]


def _config(tmp_path, n=6, **extra):
    doc = {"name": "small", "generate": {"fields": ["demo", "paper-2"], "n": n, "seed": 11},
           "methods": METHODS, "egcpp_node_budget": 3000, **extra}
    path = tmp_path / "small.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.fixture(scope="module")
def two_workers(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("batch")
    report = B.run(_config(tmp), tmp / "two", workers=2)
    return tmp, report


def test_every_plan_is_checked_and_none_breaks_spec_8(two_workers):
    _, report = two_workers
    table = report.run.table
    assert table.num_rows == 6 * len(METHODS)
    rows = table.to_pylist()
    assert all(r["error"] == "" for r in rows), [r["error"] for r in rows if r["error"]]
    assert all(r["check_ok"] is True for r in rows)
    assert report.summary["violations"] == 0 and report.summary["errors"] == 0
    # one row per (scene, method), in config order, with the SPEC §15 columns
    assert [r["method"] for r in rows[: len(METHODS)]] == METHODS
    for col in ("scenario", "method", "seed", "length_m", "turn_deg", "time_s", "energy_kj",
                "coverage", "min_clearance_m", "uncovered_cells", "check_ok", "error", "seconds"):
        assert col in table.column_names
    assert all(r["seconds"] > 0 for r in rows)
    assert {r["seed"] for r in rows if r["method"] == "eaoa"} == {
        r["seed"] for r in rows if r["method"] == "basic"}


def test_summary_pairs_eaoa_with_every_other_method(two_workers):
    tmp, report = two_workers
    s = json.loads((tmp / "two" / "summary.json").read_text())
    assert s == json.loads(json.dumps(report.summary))
    assert set(s["paired"]) == set(METHODS) - {"eaoa"}
    for p in s["paired"].values():
        assert p["scenes"] == 6
        lo, hi = p["energy_gain_pct"]["ci95"]
        assert lo <= p["energy_gain_pct"]["mean"] <= hi
    assert (tmp / "two" / "summary.png").stat().st_size > 10_000


def test_one_worker_gives_the_same_table(two_workers):
    tmp, report = two_workers
    one = B.run(_config(tmp), tmp / "one", workers=1)
    assert results_digest(one.run.table) == results_digest(report.run.table)
    a = pq.read_table(tmp / "one" / "results.parquet").drop_columns(["seconds"])
    b = pq.read_table(tmp / "two" / "results.parquet").drop_columns(["seconds"])
    assert a.equals(b)


def test_a_stopped_run_resumes_where_it_was(two_workers):
    tmp, report = two_workers
    out = tmp / "resume"
    out.mkdir()
    lines = (tmp / "two" / PROGRESS).read_text().splitlines()
    kept = lines[:15]
    # a run stopped while writing leaves a torn last line: it is ignored and redone
    (out / PROGRESS).write_text("\n".join(kept) + "\n" + lines[15][: len(lines[15]) // 2])
    again = B.run(_config(tmp), out, workers=2)
    assert again.run.ran == len(lines) - len(kept)
    assert results_digest(again.run.table) == results_digest(report.run.table)
    assert B.run(_config(tmp), out, workers=1).run.ran == 0  # nothing left to do


def test_a_failing_scene_is_written_as_a_scenario_that_reproduces_it(tmp_path):
    bad = tmp_path / "scenes" / "broken.yaml"
    bad.parent.mkdir()
    # an obstacle file that is not there: each method's task fails on loading it
    bad.write_text(yaml.safe_dump({"area": {"polygon": [[0, 0], [80, 0], [80, 60], [0, 60]]},
                                   "obstacles": {"file": "trees.geojson"}}))
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(yaml.safe_dump({"scenarios": ["scenes/*.yaml", "demo"],
                                   "methods": ["eaoa", "basic"]}))
    report = B.run(cfg, tmp_path / "out", workers=1)
    rows = report.run.table.to_pylist()
    failed = [r for r in rows if r["error"]]
    assert {r["scenario"] for r in failed} == {"broken"} and len(failed) == 2
    assert all("trees.geojson" in r["error"] for r in failed)
    assert all(r["error"] == "" for r in rows if r["scenario"] == "demo")
    files = sorted((tmp_path / "out" / "failures").glob("*.yaml"))
    assert [f.name for f in files] == ["broken--basic.yaml", "broken--eaoa.yaml"]
    with pytest.raises(EaoaError, match=r"trees\.geojson"):  # the same failure, from anywhere
        load_scenario(files[0])
    # the scene mended and its tasks run again: their failure files go, a file of one's own stays
    bad.write_text(yaml.safe_dump({"area": {"polygon": [[0, 0], [80, 0], [80, 60], [0, 60]]}}))
    progress = tmp_path / "out" / PROGRESS
    progress.write_text("".join(line for line in progress.read_text().splitlines(keepends=True)
                                if '"broken"' not in line))
    (tmp_path / "out" / "failures" / "notes.txt").write_text("mine")
    again = B.run(cfg, tmp_path / "out", workers=1)
    assert again.run.ran == 2 and again.run.failures == ()
    assert sorted(f.name for f in (tmp_path / "out" / "failures").iterdir()) == ["notes.txt"]


def test_a_scene_without_a_plan_is_its_answer_not_an_error(tmp_path):
    scene = tmp_path / "scenes" / "blocked.yaml"
    scene.parent.mkdir()
    # one box over the whole field: discard keeps no cell; eaoa climbs over it
    scene.write_text(yaml.safe_dump({
        "area": {"polygon": [[0, 0], [30, 0], [30, 30], [0, 30]]},
        "obstacles": [{"type": "box", "footprint": [[-5, -5], [35, -5], [35, 35], [-5, 35]],
                       "base": 0, "top": 8}]}))
    cfg = tmp_path / "blocked-batch.yaml"
    cfg.write_text(yaml.safe_dump({"scenarios": ["scenes/*.yaml"], "methods": ["eaoa", "discard"]}))
    report = B.run(cfg, tmp_path / "out", workers=1)
    eaoa, discard = report.run.table.to_pylist()
    assert eaoa["error"] == "" and eaoa["check_ok"] is True
    assert discard["error"].startswith(NO_PLAN + "discard: every cell")
    s = report.summary
    assert (s["errors"], s["no_plan"]) == (0, 1)
    assert s["methods"]["discard"]["no_plan"] == 1
    # still written out, as a scenario that gives the same answer
    assert [f.name for f in (tmp_path / "out" / "failures").glob("*.yaml")] == [
        "blocked--discard.yaml"]


def _cli(capsys, *args):
    with pytest.raises(SystemExit) as ex:
        main(list(args))
    cap = capsys.readouterr()
    return ex.value.code, cap.out, cap.err


@pytest.mark.parametrize("doc, needle", [
    ({"generate": {"fields": ["demo"], "n": 2}, "methods": ["teleport"]}, "unknown method"),
    ({"generate": {"fields": ["demo"], "n": 2}, "metods": ["eaoa"]}, "did you mean 'methods'"),
    ({"methods": ["eaoa"]}, "nothing to run"),
    ({"generate": {"fields": ["demo"], "n": 0}}, "generate.n"),
    ({"generate": {"fields": ["demo"], "n": 2, "altitude": [15, 8]}}, "not a range"),
    ({"generate": {"fields": ["nowhere.geojson"], "n": 2}}, "no such field file"),
    ({"scenarios": ["missing/*.yaml"]}, "no file matches"),
    ({"generate": {"fields": ["demo"], "n": 2, "obstacles": {"kinds": {"tre": 1}}}},
     "did you mean 'tree'"),
    ({"generate": {"fields": ["demo"], "n": 2}, "parameters": {"uav.speed": []}},
     "at least one value"),
])
def test_bad_config_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, doc, needle):
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(yaml.safe_dump(doc))
    code, out, err = _cli(capsys, "batch", str(cfg), "--out", str(tmp_path / "o"), "--workers", "1")
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and needle in err, err
    assert out == "" and not (tmp_path / "o").exists()


def test_summary_of_a_folder_without_results_is_one_line(tmp_path, capsys):
    code, _, err = _cli(capsys, "batch", "--summary", str(tmp_path))
    assert code == 2 and "no results.parquet" in err


def test_generate_writes_scenes_that_plan(tmp_path, capsys):
    code, out, err = _cli(capsys, "generate", "--field", "paper-1", "--n", "3", "--seed", "4",
                          "--out", str(tmp_path / "scenes"))
    assert code == 0, err
    files = sorted((tmp_path / "scenes").glob("*.yaml"))
    assert len(files) == 3 and "3 scenario file(s)" in out
    code, out, err = _cli(capsys, "plan", str(files[0]), "--json", "-m", "eaoa")
    assert code == 0, err
    assert json.loads(out)["methods"]["eaoa"]["length_m"] > 0


def test_figure_19_as_a_batch_gives_the_closed_form_gains(tmp_path):
    """The shipped Figure 19 config: its mean time gain over the 12 (v, ω) points equals the
    mean of `eaoa sweep`'s two panels (Eq. 11 on the two paths planned once: the paths do not
    depend on v and ω), against each baseline."""
    import numpy as np

    from eaoa.batch.config import load_config
    from eaoa.paper.sensitivity import sweep
    from eaoa.pipeline import compare

    cfg = load_config("figure-19")
    report = B.run(cfg, tmp_path / "fig19", workers=2)
    assert report.summary["violations"] == 0 and report.summary["errors"] == 0
    sc = load_scenario("paper-1")
    for base in ("basic-edge", "basic"):
        p = report.summary["paired"][base]
        assert p["scenes"] == 12
        s = sweep(sc, base)
        gains = np.concatenate([s.gains_a, s.gains_b])
        assert p["time_gain_pct"]["mean"] == pytest.approx(gains.mean(), abs=1e-9)
    # Eq. 12 has neither v nor ω: the same energy gain at every point
    cmp = compare(sc, ["eaoa", "basic-edge"], with_coverage=False)
    e, b = cmp.outcomes["eaoa"].metrics, cmp.outcomes["basic-edge"].metrics
    energy = 100 * (b.energy_kj - e.energy_kj) / b.energy_kj
    assert report.summary["paired"]["basic-edge"]["energy_gain_pct"]["ci95"] == pytest.approx(
        [energy, energy], abs=1e-9)


def test_the_shipped_configs_load():
    from eaoa.batch.config import builtin_configs, load_config
    from eaoa.batch.tasks import build_tasks

    assert {"figure-19", "figure-23"} <= set(builtin_configs())
    tasks = build_tasks(load_config("figure-23"))
    assert len(tasks) == 24 and {t.method for t in tasks} == {"eaoa", "egcpp"}
    noise = build_tasks(load_config("noise-study"))  # 6 scenes × the eaoa family × 3 levels
    assert len(noise) == 6 * 3 * 3 and {t.method for t in noise} == {
        "eaoa", "eaoa-optimal", "eaoa-energy"}


def test_each_row_says_what_was_done_with_each_blocked_run(two_workers):
    _, report = two_workers
    rows = [r for r in report.run.table.to_pylist() if r["method"] == "eaoa"]
    runs = [run for r in rows for run in json.loads(r["runs"])]
    assert runs, "the generated scenes block some runs"
    shapes = {"direct", "held", "boxed", "route-2d", "ceiling", "none"}
    for run in runs:
        assert run["shape"] in shapes and run["cells"] and run["obstacles"]


def test_scenes_with_a_home_are_checked_on_the_whole_flight(two_workers):
    _, report = two_workers
    rows = report.run.table.to_pylist()
    # demo and paper-2 carry an origin: every plan's whole flight (take-off to landing) passed
    assert all(r["flight"] is True and r["check_ok"] is True for r in rows)
