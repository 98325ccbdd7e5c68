"""Checks of scripts/plot_report.py: every line of a figure has its own style, and a report's
figures have readable legends (run by ctest with Debian's python3)."""
import importlib.util
import os
import sys
import unittest

SCRIPT = sys.argv.pop(1) if len(sys.argv) > 1 else "scripts/plot_report.py"
spec = importlib.util.spec_from_file_location("plot_report", SCRIPT)
plot_report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot_report)


class StylesTest(unittest.TestCase):
    def test_every_line_of_a_figure_is_unique(self):
        for n in range(1, 41):
            s = plot_report.styles(n)
            self.assertEqual(len(set(s)), n, "styles repeat among %d lines" % n)

    def test_colour_and_line_style_never_repeat_together(self):
        # the budget-use figure has 14 lines (more with extra panels)
        s = plot_report.styles(20)
        self.assertEqual(len({(c, l) for c, l, _ in s}), 20)

    def test_ten_lines_have_ten_colours(self):
        self.assertEqual(len({c for c, _, _ in plot_report.styles(10)}), 10)

    def test_teacher_names_are_readable_and_distinct(self):
        names = plot_report.TEACHER_NAMES
        for key, name in names.items():
            self.assertNotEqual(key, name)
        self.assertEqual(len(set(names.values())), len(names))


class FiguresTest(unittest.TestCase):
    def test_fourteen_budget_lines_and_labelled_curves(self):
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            self.skipTest("matplotlib is not installed")
        import csv
        import tempfile
        with tempfile.TemporaryDirectory() as out:
            os.makedirs(os.path.join(out, "data"))
            labels = ["low: method %d (known)" % i for i in range(14)]
            with open(os.path.join(out, "data", "budget_use.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["label", "episode", "advice_used"])
                for i, label in enumerate(labels):
                    for e in range(1, 6):
                        w.writerow([label, e, i * e])
            with open(os.path.join(out, "data", "curves.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["figure", "label", "episodes", "mean", "ci_low", "ci_high"])
                for label in ["Zimmer (known)", "No advice"]:
                    for e in (0, 10):
                        w.writerow(["low_known", label, e, 100, 90, 110])
            with open(os.path.join(out, "data", "figures.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["figure", "title", "xlabel", "ylabel"])
                w.writerow(["low_known", "Low, known", "training episodes", "score (points)"])
            self.assertEqual(plot_report.main(out), 0)
            for name in ("budget_use.png", "curves_low_known.png"):
                self.assertTrue(os.path.getsize(os.path.join(out, "figures", name)) > 0)


class AnyExperimentTest(unittest.TestCase):
    """The figures of data/plot_*.csv (what `ltt plot` and the report of any experiment
    draw), in every format asked for."""

    def write(self, out, name, header, rows):
        import csv
        with open(os.path.join(out, "data", name), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows(rows)

    def test_every_kind_in_every_format(self):
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            self.skipTest("matplotlib is not installed")
        import tempfile
        with tempfile.TemporaryDirectory() as out:
            os.makedirs(os.path.join(out, "data"))
            kinds = "curves;budget;scores;aggregate;poi;profile"
            self.write(out, "plot_panels.csv",
                       ["stem", "title", "experiment", "panel", "trials", "band", "figures"],
                       [["x_default", "x, panel default", "x", "default", 3, "95% CI", kinds]])
            arms = ["none", "early", "every, n=4"]  # a comma in a name survives the CSV
            line = [["x_default", a, e, 10 * e + i, 10 * e + i - 1, 10 * e + i + 1]
                    for i, a in enumerate(arms) for e in range(1, 5)]
            self.write(out, "plot_curves.csv",
                       ["stem", "label", "episodes", "mean", "low", "high"], line)
            self.write(out, "plot_budget.csv",
                       ["stem", "label", "episode", "mean", "low", "high"], line)
            self.write(out, "plot_scores.csv",
                       ["stem", "label", "measure", "mean", "low", "high"],
                       [["x_default", a, m, 5, 4, ""] for a in arms
                        for m in ("final", "average", "auc")])
            self.write(out, "plot_aggregate.csv",
                       ["stem", "label", "statistic", "estimate", "low", "high"],
                       [["x_default", a, s, 5, 4, 6] for a in arms for s in ("IQM", "mean")])
            self.write(out, "plot_poi.csv", ["stem", "first", "second", "poi", "low", "high"],
                       [["x_default", "none", "early", 0.4, 0.1, 0.7]])
            self.write(out, "plot_profiles.csv",
                       ["stem", "label", "threshold", "fraction", "low", "high"],
                       [["x_default", a, t, 1 - t / 10, 0, 1] for a in arms for t in range(11)])
            figures = os.path.join(out, "figs")
            self.assertEqual(plot_report.main(out, ["png", "pdf", "svg"], figures), 0)
            for kind in kinds.split(";"):
                for ext, head in (("png", b"\x89PNG"), ("pdf", b"%PDF"), ("svg", b"<?xml")):
                    with open(os.path.join(figures, kind + "_x_default." + ext), "rb") as f:
                        self.assertEqual(f.read(len(head)), head, kind + "." + ext)

    def test_formats_are_checked(self):
        self.assertEqual(plot_report.parse_formats(["png,svg", "pdf", "png"]),
                         ["png", "svg", "pdf"])
        self.assertEqual(plot_report.parse_formats(None), ["png"])
        with self.assertRaises(SystemExit):
            plot_report.parse_formats(["gif"])


class CommandLineTest(unittest.TestCase):
    def run_script(self, *args):
        import subprocess
        import tempfile
        with tempfile.TemporaryDirectory() as cwd:
            done = subprocess.run([sys.executable, os.path.abspath(SCRIPT), *args], cwd=cwd,
                                  capture_output=True, text=True)
            return done, sorted(os.listdir(cwd))

    def test_help_prints_usage_and_draws_nothing(self):
        # once, "--help" was taken for the report folder and a folder "--help/figures" made
        done, made = self.run_script("--help")
        self.assertEqual(done.returncode, 0)
        self.assertIn("REPORT_DIR", done.stdout)
        self.assertEqual(made, [])

    def test_an_unknown_option_is_refused(self):
        done, made = self.run_script("--bogus")
        self.assertNotEqual(done.returncode, 0)
        self.assertEqual(made, [])


if __name__ == "__main__":
    unittest.main()
