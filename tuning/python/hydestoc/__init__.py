"""hydestoc for Python: the landing simulator's local rig, its policies and
a Gymnasium-style environment, on the same C++ as the command-line tools.

    import hydestoc
    env = hydestoc.LandingEnv(scenario="wind50")
    obs, info = env.reset(seed=9811)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Keyword arguments name what hydestoc-mc's flags name (rule, scenario,
wind, h_switch_m, blend_steps, side_modulation, gains, policy, ...); a refusal
(hydestoc.InputError, a ValueError) names the flag.
"""

import os
import pathlib

# Installed, the shipped configuration lies at PREFIX/share/hydestoc/config
# and this package at PREFIX/lib/python3/dist-packages/hydestoc.
_installed_config = pathlib.Path(__file__).resolve().parents[4] / "share" / "hydestoc" / "config"
if _installed_config.is_dir():
    os.environ.setdefault("HYDESTOC_CONFIG_DIR", str(_installed_config))

from ._hydestoc import (  # noqa: E402
    ActuatorCommand,
    InputError,
    Measurement,
    Policy,
    Rig,
    TrainingEnv,
    VehicleState,
    config_dir,
    run_campaign,
    run_episode,
    set_log_level,
)
from .env import Box, LandingEnv  # noqa: E402

__all__ = [
    "ActuatorCommand",
    "Box",
    "InputError",
    "LandingEnv",
    "Measurement",
    "Policy",
    "Rig",
    "TrainingEnv",
    "VehicleState",
    "config_dir",
    "run_campaign",
    "run_episode",
    "set_log_level",
]
