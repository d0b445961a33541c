"""The plot scripts of scripts/: each draws its PNG from a tiny input and says so, bad input
is one line and exit code 2, and the shared style does what the figures rely on.

Run by ctest (`plot_scripts`) with Debian's python3 and the Agg backend; HYDRORIDE names
the binary plot_rainflow.py runs.
"""
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

import numpy as np

SCRIPTS = pathlib.Path(__file__).resolve().parents[2] / "scripts"
sys.path.insert(0, str(SCRIPTS))
import plot_style as ps  # noqa: E402
import plot_simulation  # noqa: E402

PNG = b"\x89PNG"


def write_csv(path, columns):
    names = list(columns)
    rows = zip(*(columns[n] for n in names))
    path.write_text(",".join(names) + "\n" + "".join(",".join(str(v) for v in row) + "\n" for row in rows))


class ScriptCase(unittest.TestCase):
    def setUp(self):
        self.dir = pathlib.Path(tempfile.mkdtemp(prefix="hydroride_plots_"))

    def run_script(self, name, *args, env=None):
        """Runs scripts/<name> from the scratch directory (not the repository's)."""
        return subprocess.run([sys.executable, str(SCRIPTS / name), *map(str, args)], cwd=self.dir,
                              capture_output=True, text=True, env=env)

    def assert_wrote(self, result, *pngs):
        self.assertEqual(result.returncode, 0, result.stderr)
        for png in pngs:
            self.assertEqual(pathlib.Path(png).read_bytes()[:4], PNG, png)
            self.assertIn(f"wrote {png}", result.stdout)

    def assert_bad_input(self, result, *words):
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        for word in words:
            self.assertIn(word, lines[0])


class TestStyle(unittest.TestCase):
    def test_labels_from_column_names(self):
        self.assertEqual(ps.label("rms_heave_acc_mps2"), "RMS heave acceleration [m/s²]")
        self.assertEqual(ps.label("roll_acc_radps2"), "roll acceleration [rad/s²]")
        self.assertEqual(ps.label("iso2631_wk_rms_mps2"), "ISO 2631 Wk-weighted RMS acceleration [m/s²]")
        self.assertEqual(ps.label("heave_acc_mps2_per_m"), "heave acceleration [(m/s²)/m]")
        self.assertEqual(ps.label("rms_dyn_tyre_load_ratio"), "RMS dynamic tyre load ratio [1]")
        self.assertEqual(ps.label("k_pitch"), "k pitch")

    def test_display_units(self):
        self.assertEqual(ps.display_scale("Pa", [2.6e6, 3.1e6]), (1e6, "MPa"))
        self.assertEqual(ps.display_scale("N", [5.5e5]), (1e3, "kN"))
        self.assertEqual(ps.display_scale("m", [0.004]), (1e-3, "mm"))
        self.assertEqual(ps.display_scale("N s/m", [3e5]), (1e3, "kN s/m"))

    def test_fourteen_series_have_fourteen_styles(self):
        looks = {(s["color"], s["linestyle"], s["marker"]) for s in (ps.style(k) for k in range(40))}
        self.assertEqual(len(looks), 40)

    def test_no_offset_on_an_axis(self):
        fig, axes = ps.figure()
        axes[0][0].plot([0, 1], [2.6e6, 2.6e6 + 10])
        fig.canvas.draw()
        self.assertEqual(axes[0][0].yaxis.get_major_formatter().get_offset(), "")
        ps.plt.close(fig)

    def test_labels_of_crowded_points_do_not_overlap(self):
        fig, axes = ps.figure(figsize=(5, 4))
        ax = axes[0][0]
        x, y = [1.0, 1.01, 1.02, 1.0, 1.01, 5.0], [1.0, 1.0, 1.01, 1.02, 1.02, 5.0]
        ax.scatter(x, y)
        ax.set_xlim(0, 6)
        ax.set_ylim(0, 6)
        ps.label_points(ax, x, y, [f"input number {k}" for k in range(len(x))])
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        # The text's own box (an Annotation's would take in its leader line too).
        boxes = [ps.matplotlib.text.Text.get_window_extent(t, renderer) for t in ax.texts]
        self.assertEqual(len(boxes), len(x))
        for i in range(len(boxes)):
            for j in range(i + 1, len(boxes)):
                self.assertFalse(boxes[i].overlaps(boxes[j]), (ax.texts[i].get_text(), ax.texts[j].get_text()))
        ps.plt.close(fig)


class TestSimulation(ScriptCase):
    def test_welch_psd_keeps_the_variance_of_a_sine(self):
        dt, f0, amplitude = 0.005, 2.0, 0.3
        t = np.arange(0, 60, dt)
        f, p = plot_simulation.welch_psd(amplitude * np.sin(2 * np.pi * f0 * t), dt)
        self.assertAlmostEqual(f[np.argmax(p)], f0, places=6)
        variance = np.sum(p) * (f[1] - f[0])  # Parseval: the PSD integrates to the variance
        self.assertAlmostEqual(variance / (amplitude ** 2 / 2), 1.0, delta=0.02)

    def test_a_set_shows_its_first_road_after_its_warm_up(self):
        (self.dir / "base.toml").write_text('[scenario.tmpl]\nwarmup_s = 2.5\nduration_s = 20.0\n')
        (self.dir / "study.toml").write_text(
            'include = ["base.toml"]\n[scenario.plain]\nduration_s = 10.0\n'
            '[scenario_set.roads]\ntemplate = "tmpl"\ngrid = { seed = "3..6" }\n')
        runs = plot_simulation.recorded_runs(plot_simulation.merged_study(self.dir / "study.toml"))
        self.assertEqual(runs["roads"], ("tmpl/seed=3", 4, 2.5))
        self.assertEqual(runs["plain"], ("plain", 1, 0.0))

    def make_run_directory(self):
        out = self.dir / "sim"
        (out / "roads").mkdir(parents=True)
        t = np.round(np.arange(0, 20, 0.01), 6)
        for k, controller in enumerate(("passive", "skyhook")):
            write_csv(out / "roads" / f"{controller}.csv", {
                "time_s": t, "heave_acc_mps2": np.sin(2 * np.pi * 1.3 * t) / (k + 1),
                "pitch_acc_radps2": 0.2 * np.sin(2 * np.pi * 0.9 * t), "roll_acc_radps2": 0 * t})
        (self.dir / "study.toml").write_text(
            '[scenario.tmpl]\nwarmup_s = 5.0\n[scenario_set.roads]\ntemplate = "tmpl"\ngrid = { seed = "1..16" }\n')
        return out

    def test_the_figures_leave_the_warm_up_out_and_use_log_axes(self):
        out = self.make_run_directory()
        figures = []
        saved = ps.save
        ps.save = lambda fig, path, written: (figures.append(fig), written.append(path))
        try:
            run = plot_simulation.recorded_runs(plot_simulation.merged_study(self.dir / "study.toml"))["roads"]
            plot_simulation.plot_scenario(out / "roads", ["passive", "skyhook"], run, [])
        finally:
            ps.save = saved
        time_figure, psd_figure = figures
        time_axes, psd_axes = time_figure.axes, psd_figure.axes
        self.assertEqual(len(time_axes), 2)  # roll is zero throughout: no panel
        self.assertGreaterEqual(min(time_axes[0].lines[0].get_xdata()), 5.0)
        self.assertIn("tmpl/seed=1", time_figure._suptitle.get_text())
        self.assertIn("5 s warm-up", time_figure._suptitle.get_text())
        self.assertEqual([a.get_title() for a in psd_axes], ["heave acceleration", "pitch acceleration"])
        for ax in psd_axes:
            self.assertEqual((ax.get_xscale(), ax.get_yscale()), ("log", "log"))
            low, high = ax.get_ylim()
            self.assertLessEqual(math.log10(high / low), 7.0)  # no empty decades beneath

    def test_script_writes_both_plots(self):
        out = self.make_run_directory()
        result = self.run_script("plot_simulation.py", out, "--study", self.dir / "study.toml",
                                 "--controllers", "passive,skyhook")
        self.assert_wrote(result, out / "roads_time.png", out / "roads_psd.png")

    def test_missing_directory(self):
        self.assert_bad_input(self.run_script("plot_simulation.py", self.dir / "nope"), "nope")


class TestFitAndModes(ScriptCase):
    def test_fit(self):
        out = self.dir / "fit"
        out.mkdir()
        v = np.linspace(-1, 1, 21)
        residual = np.where(np.arange(21) == 5, 9e4, 300.0 * np.sin(7 * v))
        write_csv(out / "fit_samples.csv", {"velocity_m_per_s": v, "valve_opening": 0.5 + 0 * v,
                                            "force_N": 1e5 * v + residual, "residual_N": residual,
                                            "outlier": (np.abs(residual) > 1e4).astype(int)})
        write_csv(out / "fit_curve.csv", {"velocity_m_per_s": v, "force_N_opening_0.5": 1e5 * v})
        (out / "fit.json").write_text(json.dumps({"model": "full", "loss": "huber:2000", "rmse_N": 2e4,
                                                  "rmse_inliers_N": 210.0, "residual_sigma_N": 212.0,
                                                  "r2": 0.99, "samples_used": 21}))
        self.assert_wrote(self.run_script("plot_fit.py", out), out / "fit.png")
        (out / "fit.json").write_text("{}")
        self.assert_bad_input(self.run_script("plot_fit.py", out), "rmse_N")

    def test_fit_missing_column(self):
        out = self.dir / "fit"
        out.mkdir()
        write_csv(out / "fit_samples.csv", {"velocity_m_per_s": [0, 1]})
        self.assert_bad_input(self.run_script("plot_fit.py", out), "fit_samples.csv", "valve_opening")

    def test_modes(self):
        out = self.dir / "modes"
        out.mkdir()
        f = np.geomspace(0.1, 50, 30)
        rows = {"scenario": [], "controller": [], "input": [], "frequency_Hz": [], "heave_acc_mps2_per_m": [],
                "front_left_travel_m_per_m": [], "roll_acc_radps2_per_m": []}
        for pattern in ("in_phase", "anti_phase"):
            for value in f:
                for key, item in (("scenario", "road"), ("controller", "passive"), ("input", pattern),
                                  ("frequency_Hz", value), ("heave_acc_mps2_per_m", value ** 2 / (1 + value ** 3)),
                                  ("front_left_travel_m_per_m", 1 / (1 + value)),
                                  ("roll_acc_radps2_per_m", 1e-15 * value)):  # round-off: no curve
                    rows[key].append(item)
        write_csv(out / "frequency_response.csv", rows)
        (out / "modes.json").write_text(json.dumps({"operating_points": [{
            "scenario": "road", "controller": "passive", "modes": [
                {"name": "body bounce", "frequency_Hz": 1.2, "damping_ratio": 0.2, "real_eigenvalue": False}]}]}))
        self.assert_wrote(self.run_script("plot_modes.py", out), out / "frequency_response_road_passive.png")
        self.assert_bad_input(self.run_script("plot_modes.py", self.dir), "frequency_response.csv")


class TestStudies(ScriptCase):
    def test_sensitivity(self):
        inputs = ["gain", "orifice", "payload"]
        result = {"study": "s", "morris": {"trajectories": 4, "levels": 4, "outputs": {
            "rms_heave_acc_mps2": {i: {"mu_star": 0.1 + 0.001 * k, "sigma": 0.1} for k, i in enumerate(inputs)}}},
            "sobol": {"base_samples": 64, "estimator": "jansen", "outputs": {"rms_heave_acc_mps2": {
                "converged": True, "indices": {i: {kind: {"value": 0.3, "low": 0.2, "high": 0.4}
                                                   for kind in ("first", "total")} for i in inputs}}}}}
        (self.dir / "sensitivity.json").write_text(json.dumps(result))
        self.assert_wrote(self.run_script("plot_uq.py", self.dir), self.dir / "sobol_indices.png",
                          self.dir / "morris.png")

    def test_uncertainty(self):
        outputs = ["rms_heave_acc_mps2", "max_stroke_use"]
        designs = [{"label": d, "outputs": {o: {"quantiles": {"0.5": {"value": 0.5}}} for o in outputs}}
                   for d in ("best", "study")]
        (self.dir / "uncertainty.json").write_text(json.dumps(
            {"study": "u", "samples": 20, "sampling": "lhs", "outputs": outputs, "designs": designs}))
        rng = np.random.default_rng(1)
        write_csv(self.dir / "samples.csv", {f"{d}.{o}": rng.uniform(0.4, 0.6, 20)
                                             for d in ("best", "study") for o in outputs})
        self.assert_wrote(self.run_script("plot_uq.py", self.dir), self.dir / "histograms.png",
                          self.dir / "ecdf.png")
        write_csv(self.dir / "samples.csv", {"best.rms_heave_acc_mps2": [0.5, 0.6]})
        self.assert_bad_input(self.run_script("plot_uq.py", self.dir), "samples.csv", "max_stroke_use")

    def test_front_with_and_without_the_evaluations(self):
        objectives = [{"name": "ride", "label": "ride: iso2631_wk_rms_mps2 / passive", "reference": "passive"},
                      {"name": "attitude", "label": "attitude: rms(rms_pitch_acc_radps2, rms_roll_acc_radps2) "
                       "/ passive", "reference": "passive"}]
        (self.dir / "front.json").write_text(json.dumps({
            "study": "not_a_shipped_study", "objectives": objectives, "reference_point": [1.2, 1.2],
            "hypervolume": 0.1, "evaluations": 9, "peer": {"hypervolume": 0.11},
            "markers": [{"name": "skyhook", "objectives": {"ride": 0.7, "attitude": 0.6}}]}))
        write_csv(self.dir / "front.csv", {"c_sky_front_Nspm": [3e4, 3e5, 3e6], "orifice_rear_m": [0.001, 0.002, 0.004],
                                           "obj_ride": [0.8, 0.85, 0.9], "obj_attitude": [0.9, 0.85, 0.8],
                                           "search": [0, 0, 1], "eval": [1, 2, 3], "phase": ["a", "a", "a"]})
        pngs = (self.dir / "front.png", self.dir / "front_variables.png")
        self.assert_wrote(self.run_script("plot_front.py", self.dir), *pngs)
        write_csv(self.dir / "evaluations.csv", {"obj_ride": [0.8, 0.95, 0.82], "obj_attitude": [0.9, 0.95, 0.84],
                                                 "status": ["ok"] * 3, "search": [0, 0, 1],
                                                 "phase": ["chebyshev", "peer", "peer"], "feasible": [1, 1, 1]})
        self.assert_wrote(self.run_script("plot_front.py", self.dir), *pngs)
        self.assert_bad_input(self.run_script("plot_front.py", self.dir, "--variables", "nope"), "nope")
        # The peer's front kept in front.json, validated like ours: drawn without the evaluations.
        (self.dir / "evaluations.csv").unlink()
        summary = json.loads((self.dir / "front.json").read_text())
        summary["peer"]["points"] = [
            {"objectives": {"ride": 0.78, "attitude": 0.92}, "validation": {"feasible": True}},
            {"objectives": {"ride": 0.88, "attitude": 0.79}, "validation": {"feasible": False}}]
        summary["points"] = [{"objectives": {"ride": 0.8, "attitude": 0.9}, "validation": {"feasible": False}}]
        (self.dir / "front.json").write_text(json.dumps(summary))
        self.assert_wrote(self.run_script("plot_front.py", self.dir), *pngs)

    def test_convergence(self):
        n = 30
        write_csv(self.dir / "evaluations.csv", {
            "search": [-1] + [k % 14 for k in range(n)], "eval": [0] + [k // 14 for k in range(n)],
            "phase": ["reference"] + ["global"] * n, "algorithm": [""] + ["GN_ISRES"] * n,
            "c_sky_front": [""] + list(np.geomspace(3e4, 3e6, n)), "k_pitch": [""] + list(np.linspace(0, 1, n)),
            "objective": [3.0] + list(2.9 - np.linspace(0, 0.5, n)), "feasible": [1] + [k % 3 > 0 for k in range(n)],
            "status": ["ok"] * (n + 1)})
        self.assert_wrote(self.run_script("plot_convergence.py", self.dir), self.dir / "convergence.png")
        self.assert_bad_input(self.run_script("plot_convergence.py", self.dir / "nope"), "evaluations.csv")


class TestRainflow(ScriptCase):
    def series(self):
        t = np.round(np.arange(0, 10, 0.01), 6)
        path = self.dir / "run.csv"
        write_csv(path, {"time_s": t, "twist_load_N": 1e5 * np.sin(2 * np.pi * t) + 3e4 * np.sin(11 * t)})
        return path

    def test_draws_the_matrix_of_the_binary(self):
        binary = os.environ.get("HYDRORIDE")
        if not binary:
            self.skipTest("HYDRORIDE not set (ctest sets it)")
        run = self.series()
        result = self.run_script("plot_rainflow.py", run, "--from-s", 1, "--hydroride", binary)
        self.assert_wrote(result, self.dir / "run_rainflow_twist_load_N.png")
        environment = dict(os.environ, HYDRORIDE=binary)
        result = self.run_script("plot_rainflow.py", run, "--out", self.dir / "m.png", env=environment)
        self.assert_wrote(result, self.dir / "m.png")
        result = self.run_script("plot_rainflow.py", run, "--column", "nope", env=environment)
        self.assert_bad_input(result, "nope")

    def test_a_binary_that_is_not_there(self):
        run = self.series()
        self.assert_bad_input(self.run_script("plot_rainflow.py", run, "--hydroride", self.dir / "none"),
                              "--hydroride")
        environment = dict(os.environ, HYDRORIDE=str(self.dir / "none"))
        self.assert_bad_input(self.run_script("plot_rainflow.py", run, env=environment), "HYDRORIDE",
                              str(self.dir / "none"))


if __name__ == "__main__":
    unittest.main()
