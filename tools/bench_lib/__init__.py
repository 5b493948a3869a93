"""Helpers of tools/bench-e2e: python_ride, the numpy/scipy reference ride."""
