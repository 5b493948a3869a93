"""The paper's 500-ride study on the escooter FMU (tools/study): design, Dask runner,
regression (paper eqs. 20-26), calibration of the two unknown parameters, Markdown report."""
