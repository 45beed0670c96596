"""A random-policy rollout of evonav.MazeEnv, the Gymnasium-style environment.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/random_env.py [--episodes 3] [--seed 1]

With gymnasium installed (not in Debian 12), wrap it:
    import gymnasium as gym
    class EvonavEnv(gym.Env):
        def __init__(self, **kw):
            self.env = evonav.MazeEnv(**kw)
            o, a = self.env.observation_space, self.env.action_space
            self.observation_space = gym.spaces.Box(o["low"], o["high"], o["shape"], o["dtype"])
            self.action_space = gym.spaces.Box(a["low"], a["high"], a["shape"], a["dtype"])
        def reset(self, seed=None, options=None):
            super().reset(seed=seed)
            return self.env.reset(seed, options)
        def step(self, action):
            return self.env.step(action)
"""
import argparse
import os

import numpy as np

import evonav

HERE = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--episodes", type=int, default=3)
ap.add_argument("--seed", type=int, default=1)
args = ap.parse_args()

rng = np.random.default_rng(args.seed)
env = evonav.MazeEnv(os.path.join(HERE, "..", "..", "mazes", "training.json"), start=0, max_steps=200, reward="f2")
space = env.action_space
for episode in range(args.episodes):
    obs, info = env.reset()
    total, steps, done = 0.0, 0, False
    while not done:
        action = rng.uniform(space["low"], space["high"], size=space["shape"])
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        steps += 1
        done = terminated or truncated
    print(f"episode {episode}: {steps} steps, return {total:.4f} (= F2), {'collision' if terminated else 'budget'}")
