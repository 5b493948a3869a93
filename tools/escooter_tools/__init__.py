"""Python tools of the escooter FMU: the ride, the paper's study, the benchmarks.

- `escooter_tools.fmu`: the one wrapper for driving the FMU through fmpy's FMU2Slave API;
- `escooter_tools.ride` (tools/ride): a default ride, its verdict and plot;
- `escooter_tools.study` (tools/study): the paper's 500-ride study on Dask and its report;
- `escooter_tools.bench` (tools/bench-e2e, tools/bench-compare): end-to-end benchmarks;
- `escooter_tools.plot_road`: a road profile and its PSD against the ISO 8608 classes.
"""
