# Sensor models: world truth -> messages. Depends on small world-query interfaces declared here
# (ray casting, rendering), implemented by sim/; never on MuJoCo itself.
rvio_library(sensors PUBLIC_DEPS estimator)
