"""Benchmarks of the escooter FMU: end to end (tools/bench-e2e) and against an earlier
revision (tools/bench-compare)."""
