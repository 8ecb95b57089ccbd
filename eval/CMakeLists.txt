# Trajectory files and metrics (evo's definitions), results tables, figures (via tools/plot_run.py).
rvio_library(eval PUBLIC_DEPS core nlohmann_json::nlohmann_json PRIVATE_DEPS process)
