"""The derivation cache: hits, misses, invalidation by code, the off switch, refused keys, torn entries — and that
each cached derivation gives back exactly what it computes."""

import pathlib
import pickle

import pytest
import sympy as sp

from gyrolab.core import cache


def _counting():
    calls = []

    @cache.disk_cached
    def derive(n, label="x"):
        calls.append((n, label))
        return sp.Symbol(label) ** n

    return derive, calls


def test_second_call_reads_the_disk_and_gives_the_same_value(cache_on):
    derive, calls = _counting()
    assert derive(3) == derive(3) == sp.Symbol("x") ** 3
    assert calls == [(3, "x")]
    assert derive(3, label="y") == sp.Symbol("y") ** 3 and len(calls) == 2  # other arguments, other entry
    assert len(list(cache_on.rglob("*.pickle"))) == 2


def test_a_new_process_reads_what_an_earlier_one_wrote(cache_on):
    derive, calls = _counting()
    derive(2)
    fresh, fresh_calls = _counting()  # same qualified name, as in a new session
    assert fresh(2) == sp.Symbol("x") ** 2 and fresh_calls == []


def test_changed_code_is_a_new_namespace(cache_on, monkeypatch):
    derive, calls = _counting()
    derive(2)
    monkeypatch.setattr(cache, "code_digest", lambda: "0" * 64)
    derive(2)
    assert len(calls) == 2
    assert len([p for p in cache_on.iterdir() if p.is_dir()]) == 2


def test_old_namespaces_are_pruned(cache_on, monkeypatch):
    derive, _ = _counting()
    for k in range(cache.KEPT_NAMESPACES + 2):
        monkeypatch.setattr(cache, "code_digest", lambda k=k: f"{k:02d}" * 32)
        monkeypatch.setattr(cache, "_pruned", set())
        derive(k)
    assert len([p for p in cache_on.iterdir() if p.is_dir()]) == cache.KEPT_NAMESPACES


def test_off_switch_computes_every_time_and_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("GYROLAB_CACHE", "off")
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(tmp_path))
    derive, calls = _counting()
    derive(1), derive(1)
    assert len(calls) == 2 and not list(tmp_path.iterdir())


def test_bad_switch_value(monkeypatch):
    monkeypatch.setenv("GYROLAB_CACHE", "maybe")
    with pytest.raises(
        ValueError, match=r"GYROLAB_CACHE must be 'on' or 'off' \(or 1/0, true/false, yes/no\), got 'maybe'"
    ):
        cache.cache_dir()


def test_default_location_follows_xdg(monkeypatch, tmp_path):
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.delenv("GYROLAB_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache.cache_dir() == tmp_path / "gyrolab"


@pytest.mark.parametrize("arg", [sp.Symbol("x"), [1, 2], {"a": 1}, object()])
def test_arguments_without_a_stable_key_are_refused(cache_on, arg):
    derive, calls = _counting()
    with pytest.raises(TypeError, match="disk-cached argument must be str, int, float, bool, None or a tuple"):
        derive(arg)
    assert calls == []


def test_a_result_that_cannot_be_stored_is_an_error(cache_on):
    @cache.disk_cached
    def closure():
        return lambda: 1

    with pytest.raises(TypeError, match="cannot be stored on disk"):
        closure()


def test_a_torn_entry_is_recomputed_and_rewritten(cache_on):
    derive, calls = _counting()
    derive(4)
    (entry,) = cache_on.rglob("*.pickle")
    entry.write_bytes(b"\x80\x05 torn")
    assert derive(4) == sp.Symbol("x") ** 4 and len(calls) == 2
    key, value = pickle.loads(entry.read_bytes())
    assert value == sp.Symbol("x") ** 4


def test_an_exception_is_not_stored(cache_on):
    @cache.disk_cached
    def fails(x):
        raise ValueError(f"bad {x}")

    for _ in range(2):
        with pytest.raises(ValueError, match="bad 1"):
            fails(1)
    assert not list(cache_on.rglob("*.pickle"))


# --- every cached derivation of gyrolab: what comes back from the disk equals what was computed --------------
#: Arguments to try for each disk-cached function of gyrolab (text checks take none).
ARGUMENTS = {
    # «Поза практикумом»: the Schuler compass (H = 3,2887 N·m·s) with the damper, and the floated gyro's step
    "course.confirmations.beyond.settling": (3.2887, 0.03),
    "course.confirmations.beyond.damping_error_over_latitude": (3.2887,),
    "course.confirmations.beyond.manoeuvre": (3.2887, 0.03),
    "course.confirmations.beyond.integrating_response": ("step", 0.01),
    "course.chapter3.derivations.solve_bodies": ("3.2", "4"),
    "course.chapter3.derivations.solve_equations": ("3.6", "1"),
    "course.formula_sheet.comparison": ("ГМ, кути осциляції",),
    "course.chapter2.derivations.solve_dcm": ("2.1", "5"),
    "course.chapter2.derivations.solve_angular_velocity": ("2.2", "5"),
    "course.chapter2.derivations.solve_gimbal_dcm": ("2",),
    "course.chapter2.derivations.solve_gimbal_rates": ("2",),
    "course.chapter2.derivations.solve_point": ("7",),
    "course.chapter2.derivations.methods_agree": ("7",),
    "course.chapter4.tasks._task_change_ratio": ("4.5", 0),
    "course.chapter3.derivations.task_3_4": (3,),
    "mechanics.models._gyropendulum_equations": (True, "oscillation"),
    "course.experiments.textbook_comparison": ("4.1", "2"),
    "course.confirmations.chapter2.confirm": ("2.16",),
    "course.confirmations.chapter4.confirm": ("4.5",),
    "present.rendering._kept_bundle": ("gyrolab.present.kinematics_views:DcmView", "2.1", "3", ()),
    "present.figures._kept_png": ("gyrolab.present.plots:rolling_energy", (), ()),
    "present.simulation_plots._impulse_trace": (5e-4, 3e-4, 3000.0, 0.01, 0.02, 2.0),
    "present.simulation_plots._step_trace": (5e-4, 3e-4, 3000.0, 0.5, 3.0),
}


def _all_cached():
    import gyrolab.course.chapter5.derivations  # noqa: F401  («Поза практикумом»: its derivations, its runs)
    import gyrolab.course.confirmations.beyond  # noqa: F401
    import gyrolab.course.confirmations.chapter2  # noqa: F401  (the qualitative answers by the full model)
    import gyrolab.course.confirmations.chapter4  # noqa: F401
    import gyrolab.course.errata  # noqa: F401  (every proof of a text erratum)
    import gyrolab.course.experiments  # noqa: F401
    import gyrolab.present.figures  # noqa: F401
    import gyrolab.present.rendering  # noqa: F401
    import gyrolab.present.simulation_plots  # noqa: F401
    import gyrolab.present.views  # noqa: F401

    return {
        name.removeprefix("gyrolab."): f
        for name, f in cache.CACHED_FUNCTIONS.items()
        if name.startswith("gyrolab.") and "<locals>" not in name and name != "gyrolab.core.cache.square"
    }


def _first_difference(a, b, path="result"):
    """Where two results differ (None if nowhere): sympy objects by srepr, so an unevaluated Eq(a, a) that came
    back as True is a difference; objects without __eq__ by their attributes."""
    import numpy as np

    if type(a) is not type(b):
        return f"{path}: {type(a).__name__} {a!r:.80} became {type(b).__name__} {b!r:.80}"
    if isinstance(a, (sp.Basic, sp.MatrixBase)):
        return None if sp.srepr(a) == sp.srepr(b) else f"{path}: {sp.srepr(a):.120} became {sp.srepr(b):.120}"
    if isinstance(a, dict):
        if list(a) != list(b):
            return f"{path}: keys {list(a)} became {list(b)}"
        return next((d for k in a if (d := _first_difference(a[k], b[k], f"{path}[{k!r}]"))), None)
    if isinstance(a, (list, tuple)):
        if len(a) != len(b):
            return f"{path}: {len(a)} items became {len(b)}"
        return next((d for i, (x, y) in enumerate(zip(a, b)) if (d := _first_difference(x, y, f"{path}[{i}]"))), None)
    if isinstance(a, np.ndarray):
        return None if np.array_equal(a, b) else f"{path}: array changed"
    if hasattr(a, "__dataclass_fields__"):
        return _first_difference(
            {f: getattr(a, f) for f in a.__dataclass_fields__}, {f: getattr(b, f) for f in b.__dataclass_fields__}, path
        )
    if hasattr(a, "__dict__"):
        return _first_difference(vars(a), vars(b), path)
    return None if a == b else f"{path}: {a!r:.80} became {b!r:.80}"


def test_every_cached_function_has_a_round_trip_test():
    assert len(_all_cached()) > 30
    for name, args in ARGUMENTS.items():
        assert name in _all_cached(), name


@pytest.mark.parametrize("name", sorted(_all_cached()))
def test_a_cached_derivation_comes_back_unchanged(cache_on, name):
    func = _all_cached()[name]
    args = ARGUMENTS.get(name, ())
    fresh = func.uncached(*args)
    func(*args)  # computes and stores (a derivation that calls other cached ones stores those too)
    (entry,) = cache_on.glob(f"*/gyrolab.{name}/*.pickle")
    _, stored = pickle.loads(entry.read_bytes())
    assert _first_difference(fresh, stored) is None, _first_difference(fresh, stored)
    assert _first_difference(fresh, func(*args)) is None  # and the call that reads it


# --- found in review ------------------------------------------------------------------------------------------
def test_prune_and_clear_touch_only_namespaces(cache_on, monkeypatch):
    for other in ("notebooks", "homework", "old"):
        (cache_on / other).mkdir()
        (cache_on / other / "keep.txt").write_text("not ours")
    derive, _ = _counting()
    for k in range(cache.KEPT_NAMESPACES + 2):
        monkeypatch.setattr(cache, "code_digest", lambda k=k: f"{k:02d}" * 32)
        monkeypatch.setattr(cache, "_pruned", set())
        derive(k)
    assert cache.clear() == cache.KEPT_NAMESPACES
    assert sorted(p.name for p in cache_on.iterdir()) == ["homework", "notebooks", "old"]
    assert all((cache_on / d / "keep.txt").exists() for d in ("homework", "notebooks", "old"))


def test_files_changed_after_import_turn_the_cache_off_for_the_process(cache_on, monkeypatch):
    monkeypatch.setattr(cache, "_STAMP_AT_IMPORT", (("edited", 0, 0),))
    monkeypatch.setattr(cache, "_changed_since_import", False)
    monkeypatch.setattr(cache, "_last_check", [0.0])
    derive, calls = _counting()
    derive(5), derive(5)
    assert len(calls) == 2 and not list(cache_on.rglob("*.pickle"))


@pytest.mark.parametrize(
    "value,on", [("off", False), ("0", False), ("False", False), ("no", False), ("on", True), ("1", True), ("", True)]
)
def test_switch_spellings(monkeypatch, value, on):
    monkeypatch.setenv("GYROLAB_CACHE", value)
    assert (cache.cache_dir() is not None) is on


def test_home_in_the_cache_directory_is_expanded(monkeypatch, tmp_path):
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setenv("GYROLAB_CACHE_DIR", "~/gl-cache")
    assert cache.cache_dir() == tmp_path / "gl-cache"


def test_unstable_arguments_are_refused_with_the_cache_off_too(monkeypatch):
    import numpy as np

    monkeypatch.setenv("GYROLAB_CACHE", "off")
    derive, calls = _counting()
    with pytest.raises(TypeError, match="got int64"):
        derive(np.int64(3))
    assert calls == []


def test_a_modified_copy_of_a_qualitative_task_uses_its_own_data():
    import dataclasses

    from gyrolab.course.chapter4.tasks import CHANGE_TASKS, _task_change_ratio, change_ratio

    task = next(t for t in CHANGE_TASKS if t.scale)
    copy = dataclasses.replace(task, scale={k: 3 * v for k, v in task.scale.items()})
    solution = copy.solve()
    for ch in copy.changes:
        expected = float(change_ratio(ch, copy.scale, copy.planets).evalf())
        assert float(solution.results[ch.result].magnitude) == pytest.approx(expected)
    with pytest.raises(KeyError, match="no change 99 of a qualitative task"):
        _task_change_ratio.uncached(task.id, 99)


def test_a_view_class_outside_gyrolab_is_typeset_afresh(cache_on):
    from gyrolab.present.kinematics_views import DcmView
    from gyrolab.present.rendering import view

    class Mine(DcmView):
        def _markdown(self):
            return "mine: " + super()._markdown()[:10]

    assert view(Mine, "2.1", "2").bundle["text/markdown"].startswith("mine: ")
    assert not list(
        cache_on.glob("*/gyrolab.present.rendering._kept_bundle/*.pickle")
    )  # (the solution's derivation is kept)


VIEWS = [
    ("kinematics_views", "DcmView", "2.1", "3"),
    ("kinematics_views", "AngularVelocityView", "2.2", "7"),
    ("kinematics_views", "GimbalRatesView", "2.6", "1"),
    ("kinematics_views", "PointKinematicsView", "2.7", "5"),
    ("kinematics_views", "PointKinematicsTable", "2.7", None),
    ("equations_views", "BodyQuantitiesView", "3.2", "4"),
    ("equations_views", "EquationsView", "3.5", "2"),
    ("views", "SolutionView", "4.1", "3"),
    ("simulation_views", "SimulationComparisonView", "2.13", "2"),
    ("plots", "rotation_frames", "2.3", "4"),
]


@pytest.mark.parametrize("module,name,task_id,variant", VIEWS)
def test_what_a_view_keeps_is_what_it_shows_afresh(cache_on, module, name, task_id, variant):
    """A view of a book task by its number is kept; the same view of the task object is rendered afresh: equal."""
    import importlib

    from gyrolab import get_task
    from gyrolab.present.rendering import view

    render = getattr(importlib.import_module(f"gyrolab.present.{module}"), name)
    kept = view(render, task_id, variant).bundle
    assert len(list(cache_on.glob("*/gyrolab.present.rendering._kept_bundle/*.pickle"))) == 1
    assert view(render, task_id, variant).bundle == kept == view(render, get_task(task_id), variant).bundle
    assert "text/plain" in kept and ("text/markdown" in kept or "image/png" in kept)


# --- issue 26: clearing deletes only what gyrolab marked, and never a home or a project (review defect 10) ----------
def test_clear_removes_only_marked_namespaces(cache_on):
    derive, _ = _counting()
    derive(2)
    (ours,) = [p for p in cache_on.iterdir() if p.is_dir()]
    assert (ours / cache.NAMESPACE_MARK).is_file()
    foreign = cache_on / "0123456789abcdef0123"  # named like a namespace, not made by gyrolab
    foreign.mkdir()
    (foreign / "photo.jpg").write_bytes(b"not ours")
    forged = cache_on / "fedcba9876543210fedc"  # a mark that names another namespace
    forged.mkdir()
    (forged / cache.NAMESPACE_MARK).write_text('{"kind": "gyrolab derivation cache namespace", "namespace": "x"}')
    assert cache.clear() == 1
    assert sorted(p.name for p in cache_on.iterdir()) == sorted([foreign.name, forged.name])
    assert (foreign / "photo.jpg").read_bytes() == b"not ours"


@pytest.mark.parametrize("where", ["home", "root", "project", "git", "inside-project"])
def test_clear_refuses_a_home_root_or_project_folder(tmp_path, monkeypatch, capsys, where):
    from gyrolab.cli.commands import main
    from gyrolab.core.folders import project_root

    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))
    folder = {
        "home": home,
        "root": pathlib.Path("/"),
        "project": project_root() or tmp_path,
        "git": tmp_path / "repo",
        "inside-project": (project_root() or tmp_path) / "gyrolab",
    }[where]
    if where == "git":
        (folder / ".git").mkdir(parents=True)
    victim = None
    if where in ("home", "git"):
        victim = folder / "0123456789abcdef0123"  # the review's: any folder named like 20 hex digits went
        victim.mkdir()
        (victim / cache.NAMESPACE_MARK).write_text(
            '{"kind": "gyrolab derivation cache namespace", "namespace": "0123456789abcdef0123"}'
        )
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(folder))
    assert main(["cache", "--clear"]) == 1
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and "не очищено" in err and "Traceback" not in err
    if victim is not None:
        assert victim.is_dir()
