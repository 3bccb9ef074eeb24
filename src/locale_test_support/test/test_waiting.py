"""wait_until returns as soon as the condition holds, and the condition's last value at the deadline."""

import time
import unittest

from locale_test_support import wait_until


class WaitUntilTest(unittest.TestCase):
    def test_returns_when_true(self):
        start = time.time()
        values = iter([0, 0, 7])
        self.assertEqual(wait_until(lambda: next(values), timeout=5.0, period=0.01), 7)
        self.assertLess(time.time() - start, 1.0)

    def test_times_out_with_the_last_value(self):
        start = time.time()
        self.assertEqual(wait_until(lambda: None, timeout=0.2, period=0.05), None)
        self.assertGreaterEqual(time.time() - start, 0.2)


if __name__ == "__main__":
    unittest.main()
