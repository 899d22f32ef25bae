"""Where tools/plot/sweep.py puts a learning curve: a panel per env setting (an env=... override,
or the folder of the config label, as in the MuJoCo grid's config=hopper-no-pos/sac), a line per
the rest of the group. Usage: sweep_panels_test.py TOOLS_PLOT_DIR"""
import importlib.util
import os
import sys
import unittest

PLOT_DIR = sys.argv.pop(1)
sys.path.insert(0, PLOT_DIR)
spec = importlib.util.spec_from_file_location("sweep", os.path.join(PLOT_DIR, "sweep.py"))
sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sweep)


class PanelAndLine(unittest.TestCase):
    def test_env_setting_is_the_panel(self):
        self.assertEqual(sweep.panel_and_line("env=hopper-gauss-wind method=ode"), ("hopper-gauss-wind", "method=ode"))
        self.assertEqual(sweep.panel_and_line("env=hopper-gauss-wind"), ("hopper-gauss-wind", "all"))

    def test_config_folder_is_the_panel(self):
        self.assertEqual(sweep.panel_and_line("config=hopper-no-pos/sac"), ("hopper-no-pos", "sac"))
        self.assertEqual(sweep.panel_and_line("config=swimmer/mbpo lr=3"), ("swimmer", "mbpo lr=3"))
        # An env override wins over the config's folder, which then stays in the line.
        self.assertEqual(sweep.panel_and_line("config=a/sac env=walker2d-gauss-wind"), ("walker2d-gauss-wind", "config=a/sac"))

    def test_otherwise_one_panel(self):
        self.assertEqual(sweep.panel_and_line("config=adaptation-det"), ("", "config=adaptation-det"))
        self.assertEqual(sweep.panel_and_line(""), ("", "all"))


if __name__ == "__main__":
    unittest.main()
