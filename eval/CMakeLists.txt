# Trajectory files and metrics (evo's definitions). Depends only on the estimator's basic types.
rvio_library(eval PUBLIC_DEPS estimator)
