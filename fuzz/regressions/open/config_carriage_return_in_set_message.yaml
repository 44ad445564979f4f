xy
