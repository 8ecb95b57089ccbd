# Trajectory files and metrics (evo's definitions), results tables, figures (via tools/plot_run.py).
rvio_library(eval PUBLIC_DEPS core PRIVATE_DEPS process)
