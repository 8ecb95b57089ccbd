# Sensor models: world truth -> messages. Depends on small world-query interfaces declared here
# (ray casting), implemented by sim/world; never on MuJoCo itself.
rvio_library(sensors PUBLIC_DEPS core config)
