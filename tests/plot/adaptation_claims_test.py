"""The claim verdicts of tools/plot/cartpole-adaptation.py on hand-made curves whose verdicts
are known: a 1-point lead is a tie, not a win; one length far behind sinks a win; a flat or
barely falling curve is no decline. Usage: adaptation_claims_test.py TOOLS_PLOT_DIR"""
import importlib.util
import os
import sys
import unittest

PLOT_DIR = sys.argv.pop(1)
sys.path.insert(0, PLOT_DIR)
spec = importlib.util.spec_from_file_location("adaptation", os.path.join(PLOT_DIR, "cartpole-adaptation.py"))
adaptation = importlib.util.module_from_spec(spec)
spec.loader.exec_module(adaptation)

DET = [1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0, 3.2]


def curves_of(**policies):
    """policy -> list of returns on DET (one seed), as deterministic-setting curves."""
    return {("deterministic", p): {L: [v] for L, v in zip(DET, values)} for p, values in policies.items()}


def verdicts(curves):
    claims = adaptation.claims_of(curves, {}, ["run"])
    return {claim: verdict for claim, verdict, _ in claims.rows}


def verdict(curves, start):
    found = [v for c, v in verdicts(curves).items() if c.startswith(start)]
    assert len(found) == 1, (start, list(verdicts(curves)))
    return found[0]


class AdaptationSummary(unittest.TestCase):
    def test_points_are_the_mean_and_spread_over_seeds(self):
        curves = {("stochastic", "scratch"): {3.0: [100.0, 300.0]},
                  ("stochastic", "ode"): {3.0: [500.0, 400.0, 300.0], 2.8: [250.0]},
                  ("deterministic", "source"): {1.0: [500.0]}}
        rows = adaptation.summary_rows(curves)
        # std over 500, 400, 300 (population): sqrt((100^2 + 0 + 100^2) / 3) = 81.65
        self.assertEqual(rows, [["deterministic", "1", "source", 1, "500.00", "0.00", "500.00", "500.00"],
                                ["stochastic", "2.8", "ode", 1, "250.00", "0.00", "250.00", "250.00"],
                                ["stochastic", "3", "ode", 3, "400.00", "81.65", "300.00", "500.00"],
                                ["stochastic", "3", "scratch", 2, "200.00", "100.00", "100.00", "300.00"]])


class AdaptationClaims(unittest.TestCase):
    flat = [500.0] * 8
    falling = [500, 480, 450, 420, 380, 330, 290, 250]  # the paper's picture of the source policy
    scratch = [200.0] * 8

    def test_a_one_point_lead_is_a_tie(self):
        c = curves_of(ode=[v + 1 for v in self.falling], source=self.falling, scratch=self.scratch)
        self.assertEqual(verdict(c, "deterministic: N-ODE adapted beats non-adapted source"), "does not hold")
        self.assertEqual(verdict(c, "deterministic: N-ODE adapted beats SAC from scratch"), "holds")

    def test_a_clear_lead_holds(self):
        c = curves_of(ode=self.flat, source=self.falling, scratch=self.scratch)
        self.assertEqual(verdict(c, "deterministic: N-ODE adapted beats non-adapted source"), "holds")

    def test_one_length_far_behind_is_no_win(self):
        ode = list(self.flat)
        ode[4] = 250.0  # 130 behind the source at L = 2.6, ahead everywhere else
        c = curves_of(ode=ode, source=self.falling, scratch=self.scratch)
        self.assertEqual(verdict(c, "deterministic: N-ODE adapted beats non-adapted source"), "does not hold")

    def test_declines(self):
        c = curves_of(ode=self.flat, source=self.falling, scratch=[500, 499, 499, 498, 497, 497, 496, 495])
        self.assertEqual(verdict(c, "deterministic: non-adapted source declines"), "holds")
        self.assertEqual(verdict(c, "deterministic: N-ODE adapted declines"), "does not hold")  # flat
        self.assertEqual(verdict(c, "deterministic: SAC from scratch (2k) declines"), "does not hold")  # 5 of 500

    def test_nearly_identical(self):
        close = curves_of(ode=self.falling, ens=[v - 20 for v in self.falling], source=self.falling)
        apart = curves_of(ode=self.falling, ens=[v - 30 for v in self.falling], source=self.falling)
        self.assertEqual(verdict(close, "deterministic: N-ODE adapted and ensemble adapted"), "holds")
        self.assertEqual(verdict(apart, "deterministic: N-ODE adapted and ensemble adapted"), "does not hold")

    def test_only_the_claimed_lengths_count(self):
        # Far behind at L = 1.0 (outside 1.8-3.2) does not matter.
        c = curves_of(ode=self.flat, source=self.falling)
        c[("deterministic", "ode")][1.0] = [0.0]
        c[("deterministic", "source")][1.0] = [500.0]
        self.assertEqual(verdict(c, "deterministic: N-ODE adapted beats non-adapted source"), "holds")

    def test_data_efficiency_is_judged_per_setting(self):
        # Pooled, the two settings would average to 2.65e-3 against 1.7e-3 (within 1.5x).
        efficiency = {("deterministic", "augmented", 2000): [2.5e-4], ("deterministic", "scratch-large", 512000): [4e-5],
                      ("stochastic", "augmented", 2000): [5e-3], ("stochastic", "scratch-large", 512000): [3.4e-3]}
        claims = adaptation.claims_of(curves_of(ode=self.flat, source=self.falling), efficiency, ["a", "b"])
        got = {c.split(":")[0]: v for c, v, _ in claims.rows if "augmented model" in c}
        self.assertEqual(got, {"deterministic": "does not hold", "stochastic": "holds"})

    def test_robustness_at_the_cap_is_a_tie(self):
        det = curves_of(source=[500, 499, 498, 497, 497, 496, 496, 495])
        sto = {("stochastic", "source"): {L: [500.0] for L in (2.6, 2.8, 3.0, 3.2, 3.4, 3.6, 3.8)}}
        claims = adaptation.claims_of({**det, **sto}, {}, ["a", "b"])
        got = [v for c, v, _ in claims.rows if c.startswith("the stochastic source policy is more robust")]
        self.assertEqual(got, ["does not hold"])

    def test_the_stochastic_ensemble_may_drop_at_two_lengths(self):
        lengths = (2.6, 2.8, 3.0, 3.2, 3.4, 3.6, 3.8)
        ode = [500, 500, 490, 480, 470, 450, 430]

        def verdict_for(ens):
            c = {("stochastic", "ode"): {L: [v] for L, v in zip(lengths, ode)},
                 ("stochastic", "ens"): {L: [v] for L, v in zip(lengths, ens)}}
            return verdict(c, "stochastic: N-ODE adapted and ensemble adapted are comparable")

        self.assertEqual(verdict_for([500, 440, 490, 480, 470, 390, 430]), "holds")  # 2 drops
        self.assertEqual(verdict_for([500, 440, 490, 420, 470, 390, 430]), "does not hold")  # 3 drops
        self.assertEqual(verdict_for([500, 500, 490, 480, 470, 50, 30]), "does not hold")  # mean gap 114

    def test_the_adaptation_gain_is_compared_per_policy_across_settings(self):
        sto_lengths = (2.6, 2.8, 3.0, 3.2, 3.4, 3.6, 3.8)

        def both(det_gain, sto_gain):
            det = curves_of(ode=[v + det_gain for v in self.falling], source=self.falling)
            sto = {("stochastic", "source"): {L: [400.0] for L in sto_lengths},
                   ("stochastic", "ode"): {L: [400.0 + sto_gain] for L in sto_lengths}}
            claims = adaptation.claims_of({**det, **sto}, {}, ["a", "b"])
            return [v for c, v, _ in claims.rows if c.startswith("N-ODE adapted gains more")]

        self.assertEqual(both(det_gain=10, sto_gain=30), ["holds"])
        self.assertEqual(both(det_gain=10, sto_gain=14), ["does not hold"])  # 4 more: a tie
        self.assertEqual(both(det_gain=30, sto_gain=10), ["does not hold"])
        # No verdict for a policy that one setting lacks (the SDE drift is stochastic only).
        det = curves_of(ode=self.flat, source=self.falling)
        sto = {("stochastic", "source"): {2.6: [400.0]}, ("stochastic", "sde"): {2.6: [450.0]}}
        rows = adaptation.claims_of({**det, **sto}, {}, ["a", "b"]).rows
        self.assertFalse([c for c, _, _ in rows if "gains more" in c])


if __name__ == "__main__":
    unittest.main()
