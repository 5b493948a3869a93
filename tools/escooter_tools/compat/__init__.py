"""The compatibility table (docs/compatibility.md): the FMUs and the commute system under every
master and engine at hand, each row a ride that finished or not, its deviation from the
Co-Simulation reference and its wall time. `tools/compat` runs it (`python -m
escooter_tools.compat`)."""
