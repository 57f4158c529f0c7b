"""robofmu's Python tools: studies on Dask (robofmu.study) and 3D views of runs (robofmu.view)."""
