# Scene generators: MJCF fragments (assets + static world geoms + lights) built from a seed.
# Plain text generation; no MuJoCo dependency (sim/world compiles the result).
rvio_library(scenes PUBLIC_DEPS core)
