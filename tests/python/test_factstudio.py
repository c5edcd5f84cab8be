"""The Python package against the command line: every number it returns for the shipped
scenes is the command line's JSON for the same scene and options, arrays have their
documented shapes, a render is `factstudio render`'s PNG pixel for pixel, errors are Python
exceptions with their place, and no bad call crashes the interpreter.
Run by ctest: PYTHONPATH names build/python, FACTSTUDIO_BIN the program."""
import concurrent.futures
import json
import math
import os
import random
import subprocess

import numpy as np
import pytest

import factstudio

SOURCE = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ["FACTSTUDIO_BIN"]
SCENES = ["fig3-three-wires", "fig6-two-wires", "fig7-stewart-platform", "fig9-tca-hexapod", "fig10-tca-robot"]


def scene_path(name):
    return os.path.join(SOURCE, "scenes", name + ".yaml")


def cli_json(*args):
    r = subprocess.run([BIN, *args, "--json"], capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    return json.loads(r.stdout)


def close(a, b, path="report"):
    """a and b alike, numbers to 1e-12 relative (of the larger, or absolute below 1e-300)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), path
        for k in a:
            close(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), path
        for k, (x, y) in enumerate(zip(a, b)):
            close(x, y, f"{path}[{k}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= 1e-12 * max(abs(a), abs(b), 1e-300), f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


@pytest.mark.parametrize("name", SCENES)
@pytest.mark.parametrize("model", ["linear", "large"])
def test_analysis_is_the_command_lines(name, model):
    result = factstudio.load(scene_path(name)).analyze(model=model)
    close(result.report, cli_json("analyze", scene_path(name), "--model", model))
    # Every typed field is its report's number.
    assert result.stiffness.shape == (6, 6) and result.stiffness.dtype == np.float64
    np.testing.assert_array_equal(result.stiffness, np.array(result.report["stiffness"]["K_TW"]))
    assert result.freedom_space.basis.shape[1] == 6
    assert len(result.motions) == len(result.report["motions"])
    for m, j in zip(result.motions, result.report["motions"]):
        assert m.twist.shape == (6,)
        np.testing.assert_array_equal(m.twist, j["twist"])
        assert m.dtheta == j["dtheta"]
        np.testing.assert_array_equal(m.translation, j["at_reference"]["translation"])
        if m.large is not None:
            assert model == "large"
            assert m.large.pose.shape == (4, 4)
            R = m.large.pose[:3, :3]
            np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
            np.testing.assert_allclose(m.large.pose[:3, 3], j["large"]["pose"]["translation"], rtol=0, atol=0)
            for leg, lj in zip(m.large.legs, j["large"]["legs"]):
                assert leg.centre_line.ndim == 2 and leg.centre_line.shape[1] == 3
                np.testing.assert_array_equal(leg.centre_line, lj["centre_line"])
                assert leg.ground_wrench is None or leg.ground_wrench.shape == (6,)


def test_set_is_the_command_lines_set():
    path = scene_path("fig10-tca-robot")
    ours = factstudio.load(path, set={"constraints[0].diameter": 0.6}).analyze()
    close(ours.report, cli_json("analyze", path, "--set", "constraints[0].diameter=0.6"))


def test_solve_is_analyze_of_a_pressures_entry():
    # Fig. 10's leg 1 at 9.3 psi, reached in slider steps; analyze solves it from rest.
    robot = factstudio.load(scene_path("fig10-tca-robot"))
    for p in (3.0, 6.0, 9.3):
        s = robot.solve(pressures={"leg1": p})
    large = robot.analyze(model="large").motion("leg1 at 9.3 psi").large
    assert s.converged and not s.kept
    assert s.dtheta == pytest.approx(large.dtheta, rel=1e-9)
    np.testing.assert_allclose(s.c, large.c, rtol=1e-9)
    np.testing.assert_allclose(s.pose[:3, 3] / 0.0254, large.pose[:3, 3], rtol=1e-9, atol=1e-12)
    assert s.centre_lines["leg1"].shape == (25, 3)
    assert "pressures: [9.3 psi, 9.3 psi, 9.3 psi]" in s.scene_entry
    assert [a.name for a in robot.actuators][:3] == ["leg1.chamber1", "leg1.chamber2", "leg1.chamber3"]


def test_render_is_the_command_lines_png(tmp_path):
    from PIL import Image as PilImage
    path = scene_path("fig10-tca-robot")
    png = tmp_path / "fig.png"
    subprocess.run([BIN, "render", path, "--view", "fig11a-twists", "--size", "160x120", "--spp", "2", "-q", "-o", str(png)], check=True)
    theirs = np.asarray(PilImage.open(png).convert("RGB"))
    ours = factstudio.load(path).render("fig11a-twists", size=(160, 120), spp=2)
    assert ours.shape == (120, 160, 3) and ours.dtype == np.uint8
    np.testing.assert_array_equal(ours, theirs)
    ours.save(tmp_path / "ours.png")
    np.testing.assert_array_equal(np.asarray(PilImage.open(tmp_path / "ours.png").convert("RGB")), theirs)


def test_results_are_the_same_on_threads():
    robot = factstudio.load(scene_path("fig10-tca-robot"))
    alone = robot.analyze(model="large").report
    others = [factstudio.load(scene_path("fig10-tca-robot")) for _ in range(4)]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        for r in pool.map(lambda s: s.analyze(model="large").report, others):
            assert r == alone


def test_a_scene_error_says_where():
    text = open(scene_path("fig3-three-wires")).read().replace("../assets/", SOURCE + "/assets/").replace("diameter: 1,", "diameter: abc,", 1)
    line = 1 + text[: text.index("diameter: abc")].count("\n")
    with pytest.raises(factstudio.SceneError) as e:
        factstudio.loads(text, name="robot.yaml")
    assert isinstance(e.value, ValueError)
    assert e.value.file == "robot.yaml" and e.value.line == line and e.value.field == "constraints[0].diameter"
    r = subprocess.run([BIN, "analyze", "-"], input=text, capture_output=True, text=True)
    assert e.value.message in r.stderr


def test_a_parametric_scene_is_read_as_its_expansion():
    # A parameter set from Python moves every leg its pattern places, as --set does, and an
    # error in an expression names the expression's line.
    path = os.path.join(SOURCE, "scenes", "parametric", "fig10-parametric.yaml")
    wide = factstudio.load(path, set={"parameters.R": "1.8 in"}).analyze(model="linear")
    cli = json.loads(subprocess.run([BIN, "analyze", path, "--set", "parameters.R=1.8 in", "--model", "linear", "--json", "-q"],
                                    capture_output=True, text=True, check=True).stdout)
    assert np.array_equal(wide.stiffness, np.array(cli["stiffness"]["K_TW"]))
    text = open(path).read().replace('top: "L + 0.13 in"', 'top: "L + 0.13 deg"')
    with pytest.raises(factstudio.SceneError) as e:
        factstudio.loads(text, name=os.path.join(os.path.dirname(path), "edited.yaml"))  # its includes found beside it
    assert e.value.line == 1 + text[: text.index("L + 0.13 deg")].count("\n") and e.value.field == "parameters.top"
    assert "cannot add L (a length) and 0.13 deg (an angle)" in e.value.message


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda: factstudio.load(3), TypeError, "path"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot"), set=5), TypeError, "set"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot"), set={"constraints[0].diameter": [1]}), TypeError, "set["),
        (lambda: factstudio.load(scene_path("nope")), factstudio.SceneError, "nope"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).analyze(model="big"), ValueError, "model"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).analyze(segments=0), ValueError, "segments"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).solve(pressures={"leg9": 1}), ValueError, "leg9"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).solve(pressures={"leg1": 99}), ValueError, "outside its range"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).solve(pressures={"leg1": [1, 2]}), ValueError, "expected 3"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).render(view="nope"), factstudio.SceneError, "nope"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).render(size="big"), ValueError, "size"),
        (lambda: factstudio.load(scene_path("fig10-tca-robot")).render(spp=0), ValueError, "spp"),
    ],
)
def test_bad_arguments(call, error, words):
    with pytest.raises(error) as e:
        call()
    assert words in str(e.value)


def test_random_bad_calls_raise_and_never_crash():
    rng = random.Random(7)
    robot = factstudio.load(scene_path("fig10-tca-robot"))
    junk = [None, -1, 0, 1e308, math.nan, math.inf, "", "x" * 1000, "\x00", [], {}, [1, 2, 3], {"leg1": "a"}, {"leg1": math.nan}, b"bytes", object(), True]
    calls = [
        lambda a: robot.analyze(model=a),
        lambda a: robot.analyze(segments=a),
        lambda a: robot.solve(pressures=a),
        lambda a: robot.solve(forces=a),
        lambda a: robot.solve(model=a),
        lambda a: robot.render(view=a, size=(8, 8), spp=1),
        lambda a: robot.render(size=a, spp=1),
        lambda a: robot.render(spp=a, size=(8, 8)),
        lambda a: factstudio.loads(a),
        lambda a: factstudio.loads("name: x\n" + str(a)),
        lambda a: factstudio.load(scene_path("fig10-tca-robot"), set={"constraints[0].diameter": a}),
    ]
    for _ in range(300):
        call, arg = rng.choice(calls), rng.choice(junk)
        try:
            call(arg)
        except (TypeError, ValueError, KeyError):
            pass
    assert robot.analyze().freedom_space.type == "3DOF Type 2"  # still whole


def test_tolerance_is_the_command_lines():
    path = scene_path("fig10-tca-robot")
    ours = factstudio.tolerance(path, ["constraints[*].diameter=±0.01 in"], samples=16, seed=3, threads=2)
    close(ours.report, cli_json("tolerance", path, "--tolerance", "constraints[*].diameter=±0.01 in", "--samples", "16", "--seed", "3", "-q"))
    assert len(ours.records) == 16 * len(ours.report["motions"])
    first = ours.records[0]
    assert first["sample"] == 0 and "constraints[0].diameter" in first and "dtheta" in first
    # One thread or two: the same samples.
    alone = factstudio.tolerance(path, ["constraints[*].diameter=±0.01 in"], samples=16, seed=3, threads=1)
    assert alone.records == ours.records
    with pytest.raises(ValueError, match="samples"):
        factstudio.tolerance(path, ["constraints[*].diameter=±0.01 in"], samples=0)
    with pytest.raises(TypeError, match="tolerances"):
        factstudio.tolerance(path, [3])


def test_loads_and_pressures_are_the_command_lines():
    wires, tcas = scene_path("fig3-three-wires"), scene_path("fig10-tca-robot")
    close(factstudio.load(wires).loads([0, 0, 0, 0, 0, 1]), cli_json("loads", wires, "--twist", "0 0 0 0 0 1"))
    close(factstudio.load(tcas).pressures_for([0, 0, 0, 0, 0, 0.01]), cli_json("loads", tcas, "--twist", "0 0 0 0 0 0.01", "--pressures"))
    close(factstudio.load(tcas).pressures_for([0, 0, 0, 0, 0, 0.01], max_pressure=5, model="large"),
          cli_json("loads", tcas, "--twist", "0 0 0 0 0 0.01", "--pressures", "--max-pressure", "5 psi", "--model", "large"))
    with pytest.raises(ValueError, match="twist"):
        factstudio.load(wires).loads([0, 0, 1])


def test_points_twist_finds_a_known_rotation():
    # Three stage points turned by 0.1 rad about the line along x through (0, 0.3, 1.0) in.
    robot = factstudio.load(scene_path("fig10-tca-robot"))
    before = np.array([[1.0, 0.0, 4.75], [0.0, 1.0, 4.75], [-1.0, 0.2, 4.7]])
    th, c = 0.1, np.array([0.0, 0.3, 1.0])
    R = np.array([[1, 0, 0], [0, math.cos(th), -math.sin(th)], [0, math.sin(th), math.cos(th)]])
    r = robot.points_twist(before, (before - c) @ R.T + c)["exact_finite_screw"]
    assert r["dtheta"] == pytest.approx(0.1, rel=1e-12)
    np.testing.assert_allclose(np.abs(r["v"]), [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(r["c_nearest"], c, atol=1e-12)
    with pytest.raises(ValueError, match="before"):
        robot.points_twist([[0, 0, 0]] * 3, before)


def test_sweep_is_the_command_lines_json_lines():
    path = scene_path("fig3-three-wires")
    ours = factstudio.sweep(path, {"constraints[*].diameter": "0.8:1.2:3", "constraints[0].from[0]": "26"})
    r = subprocess.run([BIN, "sweep", path, "--set", "constraints[*].diameter=0.8:1.2:3", "--set", "constraints[0].from[0]=26", "--format", "jsonl", "-q"],
                       capture_output=True, text=True, check=True)
    theirs = [json.loads(l) for l in r.stdout.splitlines() if l]
    assert len(ours) == 3
    close(ours, theirs)
    import pandas
    assert pandas.DataFrame(ours).shape[0] == 3


def test_save_never_writes_through_a_link(tmp_path):
    image = factstudio.load(scene_path("fig10-tca-robot")).render(size=(16, 12), spp=1)
    target = tmp_path / "elsewhere.png"
    target.write_bytes(b"keep")
    (tmp_path / "link.png").symlink_to(target)
    image.save(tmp_path / "link.png")  # a new file in the link's place: what it pointed at is left
    assert target.read_bytes() == b"keep"
    assert not (tmp_path / "link.png").is_symlink()
    with pytest.raises(ValueError, match=".png"):
        image.save(tmp_path / "x.jpg")


def test_workspace_is_the_command_lines(tmp_path):
    path = scene_path("fig10-tca-robot")
    args = ["--actuate", "leg1=0 psi:9.3 psi", "--actuate", "leg2.chamber1=0 psi:5 psi", "--samples", "40"]
    subprocess.run([BIN, "workspace", path, *args, "--format", "jsonl", "--no-figure", "-o", str(tmp_path / "w"), "-q"], check=True)
    ours = factstudio.load(path).workspace(actuate=["leg1=0 psi:9.3 psi", "leg2.chamber1=0 psi:5 psi"], samples=40, threads=2)
    close(ours.summary, json.load(open(tmp_path / "w" / "workspace.json")))
    close(ours.records, [json.loads(l) for l in open(tmp_path / "w" / "samples.jsonl") if l.strip()])
    assert len(ours.records) == 40
    with pytest.raises(ValueError, match="leg9"):
        factstudio.load(path).workspace(actuate=["leg9=0 psi:1 psi"], samples=4)


def test_fit_is_the_command_lines(tmp_path):
    path = scene_path("fig10-tca-robot")
    args = ["--model", "linear", "--measured", "FEA 5 psi (Table 3)", "--free", "constraints[0].from[0]"]
    r = subprocess.run([BIN, "fit", path, *args, "--json", "-q", "--write-scene", str(tmp_path / "fitted.yaml")], capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    ours = factstudio.fit(path, ["constraints[0].from[0]"], measured=["FEA 5 psi (Table 3)"], model="linear")
    close(ours.report, json.loads(r.stdout))
    assert ours.scene_text == (tmp_path / "fitted.yaml").read_text()
    assert ours.values["constraints[0].from[0]"] == ours.report["parameters"][0]["fitted"]
    with pytest.raises(ValueError, match="nope"):
        factstudio.fit(path, ["nope"], ["FEA 5 psi (Table 3)"], model="linear")


def test_a_robot_built_in_code_is_the_scene_file():
    # Fig. 3's three wires, placed 120 deg apart by a loop instead of written out.
    r = factstudio.Robot("Three parallel wires (Figs. 3-5)", length="mm", force="N", pressure="GPa")
    r.material("wire", E="68 GPa", G="25 GPa").stage(reference_point=[0, 0, 50])
    for k, a in enumerate(np.radians([0, 120, 240])):
        x, y = 25 * math.cos(a), 25 * math.sin(a)
        r.leg(f"wire{k + 1}", [x, y, 0], [x, y, 50], diameter=1, material="wire")
    r.actuate("wire1 pulls with 1 N (Fig. 5a)", "wire1", force="1 N")
    ours = r.scene().analyze()
    theirs = factstudio.load(scene_path("fig3-three-wires")).analyze()
    assert ours.freedom_space.type == theirs.freedom_space.type and ours.afs.type == theirs.afs.type
    # The file rounds the coordinates to 1e-6 mm: the stiffness agrees to that.
    np.testing.assert_allclose(ours.stiffness, theirs.stiffness, rtol=1e-6, atol=1e-9 * np.abs(theirs.stiffness).max())
    np.testing.assert_allclose(ours.motions[0].twist, theirs.motions[0].twist, rtol=1e-6, atol=1e-12)
    # A mistake names its field.
    r.leg("bad", [0, 0, 0], [0, 0, 50], diameter="abc", material="wire")
    with pytest.raises(factstudio.SceneError) as e:
        r.scene()
    assert e.value.field == "constraints[3].diameter"


def test_si_is_the_scene_in_si():
    inches = factstudio.load(scene_path("fig10-tca-robot"))
    si = factstudio.load(scene_path("fig10-tca-robot"), units="si")
    assert si.units["length"] == "m" and si.units["pressure"] == "Pa"
    a, b = inches.analyze().motion("leg1 at 9.3 psi"), si.analyze().motion("leg1 at 9.3 psi")
    assert b.dtheta == pytest.approx(a.dtheta, rel=1e-12)
    np.testing.assert_allclose(b.translation, a.translation * 0.0254, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(b.c, a.c * 0.0254, rtol=1e-12, atol=1e-15)
    # Pressures in, too: 9.3 psi is 64,121.24 Pa.
    s = si.solve(pressures={"leg1": 9.3 * 6894.757293168361})
    assert s.dtheta == pytest.approx(inches.solve(pressures={"leg1": 9.3}).dtheta, rel=1e-9)
    with pytest.raises(ValueError, match="units"):
        factstudio.load(scene_path("fig10-tca-robot"), units="imperial")
