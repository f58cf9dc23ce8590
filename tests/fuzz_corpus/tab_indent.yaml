env:
	type: point_run
