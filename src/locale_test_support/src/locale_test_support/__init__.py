"""Shared by the stack's rostests (locale_mapping's and the whole-system ones in locale_integration_tests)."""

from locale_test_support.nodes import run_node, start_node, stop_node, tool
from locale_test_support.waiting import wait_until

__all__ = ["run_node", "start_node", "stop_node", "tool", "wait_until"]
