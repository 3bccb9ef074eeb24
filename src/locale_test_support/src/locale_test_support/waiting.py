"""Waiting for something that happens in other processes, with a deadline."""

import time


def wait_until(condition, timeout=10.0, period=0.05):
    """Polls condition() every `period` s of wall time until it is true or `timeout` s have passed;
    returns its last value (so `self.assertTrue(wait_until(...), why)` reports a timeout)."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(period)
    return condition()
