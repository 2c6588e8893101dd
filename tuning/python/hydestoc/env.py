"""A Gymnasium-style environment over the trainer's (Gymnasium itself is not
in Debian; this follows its interface without depending on it)."""

import numpy as np

from ._hydestoc import TrainingEnv

# The policy's features (components/ddpg/policy.h): the normalised state and
# the two foot contacts.
OBSERVATION_NAMES = ("dx", "dy", "vx", "vy", "theta", "omega", "leg_left", "leg_right")
ACTION_NAMES = ("fe", "fs", "psi")


class Box:
    """A box of R^n as Gymnasium's spaces.Box describes one."""

    def __init__(self, low, high, shape, dtype=np.float32):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, rng=None):
        """Uniform in a bounded box; `rng` a numpy Generator (seeded by the caller)."""
        rng = rng if rng is not None else np.random.default_rng(0)
        return rng.uniform(self.low, self.high).astype(self.dtype)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class LandingEnv:
    """The powered descent as an episodic task, the environment hydestoc-train
    trains on: the agent is the guidance source "ddpg" of the local rig.

    Observation: the 8 policy features (OBSERVATION_NAMES), float32.
    Action: fe, fs and psi / psi_max in [-1, 1] (the actor's tanh range),
    clamped and modulated by the rig's arbiter.
    Reward: the reward-shaping function `rsf` (a shipped name, e.g.
    "reference", or a YAML file), with its terminal reward.

    Seeds: reset(seed=s) begins episode 0 of the campaign seeded s; each
    reset() after it begins the next episode; options={"episode": k} picks
    episode k. Episode k of seed s is episode k of `hydestoc-mc --seed s`
    (the same scenario, noise and wind).
    """

    metadata = {"render_modes": []}
    observation_space = Box(-np.inf, np.inf, (len(OBSERVATION_NAMES),))
    action_space = Box(-1.0, 1.0, (len(ACTION_NAMES),))

    def __init__(self, rsf="reference", tvc=True, **setup):
        self._env = TrainingEnv(rsf, tvc, **setup)
        self._seed = None
        self._episode = 0
        self._ended = True

    def reset(self, *, seed=None, options=None):
        options = dict(options or {})
        episode = options.pop("episode", None)
        if options:
            raise ValueError(f"LandingEnv.reset: unknown options {sorted(options)} (expected 'episode')")
        if seed is not None:
            self._seed, self._episode = int(seed), 0
        elif self._seed is None:
            raise ValueError("LandingEnv.reset: the first reset needs seed=...")
        else:
            self._episode += 1
        if episode is not None:
            self._episode = int(episode)
        obs = self._env.reset(self._seed, self._episode)
        self._ended = False
        return obs, {"seed": self._seed, "episode": self._episode}

    def step(self, action):
        if self._ended:
            raise RuntimeError("LandingEnv.step: the episode has ended (reset first)")
        action = np.asarray(action, dtype=np.float32).reshape(-1)
        obs, reward, terminal, done = self._env.step(action)
        info = {}
        if done:
            self._ended = True
            info = self._env.score()
        return obs, reward, terminal, done and not terminal, info

    def close(self):
        pass
