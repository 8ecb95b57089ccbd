# The estimator: Eigen, OpenCV (imgproc/features2d), the shared vocabulary and YAML configuration.
# It never links MuJoCo, OSMesa, ROS or any simulator library (test/architecture enforces it).
rvio_library(estimator PUBLIC_DEPS core config opencv_imgproc opencv_features2d)
