# Scene generators: MJCF fragments (assets + static world geoms + lights) built from a seed.
# Plain text generation; no MuJoCo dependency (sim/ compiles the result).
rvio_library(scenes PUBLIC_DEPS estimator)
