"""End to end: ltt_gridworld_advice_map writes a small study, scripts/plot_gridworld.py draws
it, and bad inputs fail with a one-line message (run by ctest with Debian's python3).
Arguments: the advice-map program and the plot script."""
import os
import subprocess
import sys
import tempfile
import unittest

TOOL, SCRIPT = sys.argv.pop(1), sys.argv.pop(1)


def plot(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


class PlotGridworldTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.out = cls.dir.name
        subprocess.run([TOOL, "--out", cls.out, "--trials", "2", "--episodes", "20",
                        "--teacher", "none", "early", "importance:t=20,spacing=2"],
                       check=True, capture_output=True)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def path(self, name):
        return os.path.join(self.out, name)

    def test_the_study_writes_its_files(self):
        with open(self.path("advice_map.csv")) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], "teacher,row,col,kind,count,visits")
        self.assertEqual(len(lines), 1 + 3 * 100)
        self.assertIn('"importance:t=20,spacing=2",4,5,damage,0,0', lines)
        with open(self.path("advice_map.txt")) as f:
            text = f.read()
        self.assertIn("early: 100 pieces of advice over 2 trials", text)

    def test_maps_and_curves_are_drawn(self):
        maps, curves = self.path("maps.png"), self.path("curves.png")
        r = plot(self.path("advice_map.csv"), "--out", maps, "--curves",
                 self.path("curves.csv"), "--curves-out", curves)
        self.assertEqual(r.returncode, 0, r.stderr)
        for png in (maps, curves):
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_bad_inputs_are_refused_with_a_message(self):
        png = self.path("never.png")
        r = plot(self.path("missing.csv"), "--out", png)
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read", r.stderr)
        r = plot(self.path("curves.csv"), "--out", png)  # the wrong file
        self.assertEqual(r.returncode, 2)
        self.assertIn("expected the columns", r.stderr)
        bad = self.path("bad.csv")
        with open(bad, "w") as f:
            f.write("teacher,row,col,kind,count\nnone,0,0,lava,1\n")
        r = plot(bad, "--out", png)
        self.assertEqual(r.returncode, 2)
        self.assertIn("kind = 'lava'", r.stderr)
        with open(bad, "w") as f:
            f.write("teacher,row,col,kind,count\nnone,0,0,open,1\nnone,0,1,open,x\n")
        r = plot(bad, "--out", png)
        self.assertIn("count = 'x' is not a number", r.stderr)
        r = plot(self.path("advice_map.csv"), "--out", png, "--curves", "x.csv")
        self.assertEqual(r.returncode, 2)
        self.assertIn("go together", r.stderr)
        self.assertFalse(os.path.exists(png))


if __name__ == "__main__":
    unittest.main()
