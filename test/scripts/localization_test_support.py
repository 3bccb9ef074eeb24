"""Shared by the localization rostests: a locale database trained on a small dataset the simulator builds
(no downloaded data)."""

import os
import subprocess

from locale_test_support import tool


def build_dataset(world, robot, out, runs, seed):
    subprocess.run([tool("locale_sim", "build_dataset"), "--world", world, "--robot", robot, "--runs", str(runs),
                    "--seed", str(seed), "--jobs", "2", "--out", out], check=True, capture_output=True, timeout=300)


def trained_database(directory, world, robot, runs=3, seed=5):
    """build_dataset (runs per locale, seed) into directory/train, then build_locale_database with it as the
    training patterns: returns the database file's path."""
    train = os.path.join(directory, "train")
    build_dataset(world, robot, train, runs, seed)
    database = os.path.join(directory, "db.yaml")
    subprocess.run([tool("locale_manager", "build_locale_database"), "--world", world, "--dataset", train,
                    "--out", database], check=True, capture_output=True, timeout=60)
    return database
