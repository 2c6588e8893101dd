"""The Python module against the tools: an episode driven from Python is the
local rig's, bit for bit (same build). Run by ctest (python.module) with
PYTHONPATH at the build tree's package and HYDESTOC_MC at hydestoc-mc."""

import csv
import os
import pathlib
import subprocess
import tempfile
import unittest

import numpy as np

import hydestoc

POLICY = hydestoc.config_dir() / "policies" / "ddpg-reference.json"
SEED = 9811
EPISODES = 3
# How these episodes fly: DDPG with the side modulation, as the tables do.
SETUP = {"rule": "ddpg", "side_modulation": "sigma-delta"}


def run_mc(out, *flags):
    """hydestoc-mc's run folder for the test's episodes."""
    subprocess.run(
        [os.environ["HYDESTOC_MC"], "--episodes", str(EPISODES), "--seed", str(SEED),
         "--rule", "ddpg", "--policy", str(POLICY), "--side-modulation", "sigma-delta",
         "--out", str(out), "--log-level", "warn", *flags],
        check=True, stdout=subprocess.DEVNULL)
    with open(out / "episodes.csv", newline="") as f:
        return list(csv.DictReader(f))


def fly_from_python(rig, policy, episode):
    """One episode with Python in the loop: the C++ policy's command for each
    measurement handed to the rig as the source "ddpg"; the states it went
    through."""
    m = rig.begin_episode(SEED, episode)
    states = [rig.state]
    while not rig.done:
        m = rig.step(ddpg=tuple(policy.command(m)))
        states.append(rig.state)
    return states, rig.record()


class PythonEpisodeEqualsTheTools(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.rows = run_mc(pathlib.Path(cls.tmp.name) / "mc", "--trajectories", "0", "1", "2")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_a_python_loop_with_the_cpp_policy_flies_hydestoc_mc_bits(self):
        rig = hydestoc.Rig(**SETUP)  # no policy: "ddpg" is ours
        policy = hydestoc.Policy.load(POLICY)
        for episode, row in enumerate(self.rows):
            states, record = fly_from_python(rig, policy, episode)
            self.assertEqual(record["outcome"], row["outcome"])
            self.assertEqual(record["steps"], int(row["steps"]))
            for ours, theirs in (("miss_m", "miss_m"), ("td_vy_mps", "td_vy"),
                                 ("td_vx_mps", "td_vx"), ("fuel_kg", "fuel_kg"),
                                 ("time_s", "time_s"), ("fitness", "fitness"),
                                 ("td_time_s", "td_time_s")):
                self.assertEqual(record[ours], float(row[theirs]), f"episode {episode}: {ours}")
            trajectory = pathlib.Path(self.tmp.name) / "mc" / "trajectories" / f"episode_{episode:06d}.csv"
            with open(trajectory, newline="") as f:
                steps = list(csv.DictReader(f))
            self.assertEqual(len(steps), len(states))
            for k, (s, written) in enumerate(zip(states, steps)):
                for field in ("x_m", "y_m", "vx_mps", "vy_mps", "propellant_kg"):
                    self.assertEqual(getattr(s, field), float(written[field]),
                                     f"episode {episode} step {k}: {field}")

    def test_run_episode_gives_the_same_states_as_arrays(self):
        rig = hydestoc.Rig(**SETUP)
        policy = hydestoc.Policy.load(POLICY)
        states, record = fly_from_python(rig, policy, 1)
        flown = hydestoc.run_episode(SEED, 1, policy=str(POLICY), **SETUP)
        for field in ("x_m", "y_m", "vx_mps", "vy_mps", "theta_rad", "omega_radps", "propellant_kg"):
            np.testing.assert_array_equal(flown[field], np.array([getattr(s, field) for s in states]))
        self.assertEqual(len(flown["fe"]), len(states) - 1)  # a command per step, a state more
        self.assertEqual(set(flown["source"]), {"ddpg"})
        self.assertEqual(flown["result"]["miss_m"], record["miss_m"])

    def test_run_campaign_returns_hydestoc_mc_columns(self):
        out = pathlib.Path(self.tmp.name) / "py"
        columns = hydestoc.run_campaign(out=out, episodes=EPISODES, seed=SEED, policy=str(POLICY),
                                        jobs=2, **SETUP)
        self.assertEqual(list(columns["outcome"]), [r["outcome"] for r in self.rows])
        np.testing.assert_array_equal(columns["miss_m"], [float(r["miss_m"]) for r in self.rows])
        np.testing.assert_array_equal(columns["td_vy_mps"], [float(r["td_vy"]) for r in self.rows])
        np.testing.assert_array_equal(columns["seed"], np.array([int(r["seed"]) for r in self.rows],
                                                                dtype=np.uint64))
        mc = pathlib.Path(self.tmp.name) / "mc" / "episodes.csv"
        self.assertEqual((out / "episodes.csv").read_bytes(), mc.read_bytes())


class LandingEnvFollowsGymnasium(unittest.TestCase):
    def test_spaces_reset_and_step(self):
        env = hydestoc.LandingEnv()
        self.assertEqual(env.observation_space.shape, (8,))
        self.assertEqual(env.action_space.shape, (3,))
        obs, info = env.reset(seed=SEED)
        self.assertEqual(obs.dtype, np.float32)
        self.assertTrue(env.observation_space.contains(obs))
        self.assertEqual(info, {"seed": SEED, "episode": 0})
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        self.assertEqual(obs.shape, (8,))
        self.assertTrue(np.isfinite(reward))
        self.assertFalse(terminated or truncated)

    def test_the_shipped_policy_lands_and_the_episode_terminates(self):
        env = hydestoc.LandingEnv(scenario="reference")
        policy = hydestoc.Policy.load(POLICY)
        obs, _ = env.reset(seed=SEED)
        total, steps = 0.0, 0
        while True:
            obs, reward, terminated, truncated, info = env.step(policy.act(obs))
            total += reward
            steps += 1
            if terminated or truncated:
                break
        self.assertTrue(terminated)
        self.assertEqual(info["outcome"], "landed")
        self.assertTrue(info["success"])
        self.assertGreater(info["fitness"], 4.0)
        self.assertTrue(np.isfinite(total))
        with self.assertRaises(RuntimeError):
            env.step(policy.act(obs))

    def test_seeds_map_to_campaign_episodes(self):
        env = hydestoc.LandingEnv(scenario="wind50")

        def first_steps(**reset):
            obs, info = env.reset(**reset)
            seen = [obs]
            for _ in range(30):
                seen.append(env.step(np.array([0.7, 0.0, 0.0], dtype=np.float32))[0])
            return np.array(seen), info

        a, info_a = first_steps(seed=SEED)
        b, info_b = first_steps()  # the next episode
        c, info_c = first_steps(seed=SEED, options={"episode": 1})
        d, _ = first_steps(seed=SEED)
        self.assertEqual((info_b["episode"], info_c["episode"]), (1, 1))
        np.testing.assert_array_equal(a, d)
        np.testing.assert_array_equal(b, c)
        self.assertFalse(np.array_equal(a, b))


class BadInputIsRefusedByName(unittest.TestCase):
    def test_refusals(self):
        with self.assertRaisesRegex(ValueError, "nope"):
            hydestoc.Rig(scenario="nope")
        with self.assertRaisesRegex(ValueError, "unknown argument 'colour'"):
            hydestoc.Rig(colour="red")
        with self.assertRaisesRegex(ValueError, "'seed' has the wrong type"):
            hydestoc.Rig(seed="one")
        with self.assertRaisesRegex(ValueError, "policy=FILE"):
            hydestoc.run_episode(1, 0, rule="ddpg")
        with self.assertRaisesRegex(ValueError, "needs seed"):
            hydestoc.LandingEnv().reset()
        with self.assertRaisesRegex(ValueError, "unknown options"):
            hydestoc.LandingEnv().reset(seed=1, options={"episodes": 2})
        rig = hydestoc.Rig()
        rig.begin_episode(1, 0)
        with self.assertRaisesRegex(ValueError, r"expected \(fe, fs, psi_rad\)"):
            rig.step(ddpg=(1.0, 0.0))
        with self.assertRaisesRegex(ValueError, "'dpg' is no guidance source"):
            rig.step(dpg=(1.0, 0.0, 0.0))
        with self.assertRaisesRegex(ValueError, "out=FOLDER"):
            hydestoc.run_campaign(episodes=1)
        with self.assertRaisesRegex(ValueError, "unknown level"):
            hydestoc.set_log_level("loud")

    def test_old_spellings_still_read(self):
        # controller= and h_switch= were the keywords before the one name.
        def flown(**kwargs):
            rig = hydestoc.Rig(**kwargs)
            rig.begin_episode(3, 0)
            while not rig.done:
                rig.step()
            return rig.record()
        self.assertEqual(flown(controller="pid", h_switch=5.0), flown(rule="pid", h_switch_m=5.0))
        with self.assertRaisesRegex(ValueError, "'rule' and 'controller' are one option"):
            hydestoc.Rig(rule="pid", controller="pid")
        with self.assertRaisesRegex(ValueError, r"'h_switch_m': expected a number in \[0, 10000\]"):
            hydestoc.Rig(h_switch=-1.0)

    def test_a_rig_flies_its_own_pid_to_the_end(self):
        rig = hydestoc.Rig(rule="pid", gains=hydestoc.config_dir() / "pid_gains_hydestoc.yaml")
        rig.begin_episode(1, 0)
        while not rig.done:
            rig.step()
        self.assertEqual(rig.record()["outcome"], "landed")
        with self.assertRaisesRegex(ValueError, "has ended"):
            rig.step()


if __name__ == "__main__":
    unittest.main()
